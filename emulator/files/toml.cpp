// The one translation unit that compiles toml++'s implementation; every other
// file includes it header-only-off (TOML_HEADER_ONLY=0), which keeps builds fast.
#define TOML_IMPLEMENTATION
#include <toml++/toml.h>
