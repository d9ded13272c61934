// One result line of an accuracy job: a flat JSON object of texts and numbers
// (a number that is not finite is written null and read back as nan). Keys
// come out sorted, so equal results are equal lines.
#pragma once

#include <cmath>
#include <map>
#include <string>
#include <vector>

#include "emulator/files/input_error.hpp"

namespace maniac::accuracy {

struct Result {
  std::map<std::string, std::string> text;
  std::map<std::string, double> number;
  std::string get(const std::string& k) const {
    const auto it = text.find(k);
    return it == text.end() ? std::string() : it->second;
  }
  double num(const std::string& k) const {
    const auto it = number.find(k);
    return it == number.end() ? NAN : it->second;
  }
};

std::string json_line(const Result& r);  // ends in a newline
Result parse_result_line(const std::string& line, const Location& where);  // throws InputError
std::vector<Result> parse_results(const std::string& text, const std::string& file);
// The same result without its timing fields (what a rerun may change).
Result without_timing(Result r);

}  // namespace maniac::accuracy
