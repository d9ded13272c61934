# The assembly language: source -> statements (reader, lexer, expressions,
# notation, macros) -> places (layout) -> words (encode) -> image, listing;
# and back (disassembler).
add_library(maniac_asm STATIC
  decimal.cpp
  source.cpp
  diagnostics.cpp
  lexer.cpp
  expression.cpp
  notation.cpp
  reader.cpp
  names.cpp
  layout.cpp
  encode.cpp
  assembler.cpp
  listing.cpp
  disassembler.cpp
  annotate.cpp
)
target_include_directories(maniac_asm PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(maniac_asm PUBLIC maniac_emulator)

# Coverage for the fuzzer (tests/asm/fuzz_assembler.cpp), and the sanitizer
# runtime for everything that links this library.
if(MANIAC_FUZZ)
  target_compile_options(maniac_asm PRIVATE -fsanitize=fuzzer-no-link,address,undefined)
  target_link_options(maniac_asm INTERFACE -fsanitize=address,undefined)
endif()
