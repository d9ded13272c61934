// Where the project's data files are: the source tree the binary was built
// from, or the tree named by the MANIAC_HOME environment variable.
#pragma once

#include <string>

namespace maniac {

std::string home_directory();
std::string home_path(const std::string& relative);  // home_directory() + "/" + relative

}  // namespace maniac
