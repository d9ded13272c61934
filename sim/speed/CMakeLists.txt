# `maniac bench speed`: the emulator against the native 40-bit model of the same computation, timed in one run.
add_library(maniac_speed STATIC
  speed.cpp
)
target_include_directories(maniac_speed PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(maniac_speed PUBLIC maniac_programs maniac_sim maniac_emulator)

# The same command alone (sim/speed/instructions_per_order.sh runs it under callgrind).
add_executable(maniac-speed main.cpp)
target_link_libraries(maniac-speed PRIVATE maniac_commands)

# The same with the order loop dispatched by a switch instead of computed goto
# (its own copy of emulator/order_loop.cpp is linked before the library's),
# for the dispatch comparison in docs/performance.md.
add_executable(maniac-speed-switch main.cpp ${PROJECT_SOURCE_DIR}/emulator/order_loop.cpp)
target_compile_definitions(maniac-speed-switch PRIVATE MANIAC_SWITCH_DISPATCH=1)
target_link_libraries(maniac-speed-switch PRIVATE maniac_commands)
