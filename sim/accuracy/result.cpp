#include "sim/accuracy/result.hpp"

#include <fmt/format.h>

#include <cstdlib>

namespace maniac::accuracy {

namespace {

std::string quoted(const std::string& s) {
  std::string out = "\"";
  for (char c : s) {
    if (c == '"' || c == '\\') out += '\\';
    if (static_cast<unsigned char>(c) < 0x20) {
      out += fmt::format("\\u{:04x}", static_cast<int>(c));
      continue;
    }
    out += c;
  }
  return out + "\"";
}

}  // namespace

std::string json_line(const Result& r) {
  std::map<std::string, std::string> fields;
  for (const auto& [k, v] : r.text) fields[k] = quoted(v);
  for (const auto& [k, v] : r.number) fields[k] = std::isfinite(v) ? fmt::format("{:.17g}", v) : "null";
  std::string out = "{";
  for (const auto& [k, v] : fields) out += (out.size() > 1 ? "," : "") + quoted(k) + ":" + v;
  return out + "}\n";
}

Result parse_result_line(const std::string& line, const Location& where) {
  Result r;
  std::size_t i = 0;
  auto fail = [&](const std::string& what, const std::string& expected) {
    throw InputError({where.file, where.line, static_cast<int>(i) + 1}, what, expected);
  };
  auto skip = [&] {
    while (i < line.size() && (line[i] == ' ' || line[i] == '\t')) ++i;
  };
  auto string = [&] {
    if (i >= line.size() || line[i] != '"') fail("no string here", "\"...\"");
    std::string s;
    for (++i; i < line.size() && line[i] != '"'; ++i) {
      if (line[i] == '\\' && i + 1 < line.size()) {
        ++i;
        if (line[i] == 'u' && i + 4 < line.size()) {
          s += static_cast<char>(std::strtol(line.substr(i + 1, 4).c_str(), nullptr, 16));
          i += 4;
          continue;
        }
      }
      s += line[i];
    }
    if (i >= line.size()) fail("unterminated string", "a closing \"");
    ++i;
    return s;
  };
  skip();
  if (i >= line.size() || line[i] != '{') fail("not a JSON object", "{");
  ++i;
  skip();
  if (i < line.size() && line[i] == '}') return r;
  while (true) {
    skip();
    const std::string key = string();
    skip();
    if (i >= line.size() || line[i] != ':') fail("no ':' after a key", ":");
    ++i;
    skip();
    if (i < line.size() && line[i] == '"') {
      r.text[key] = string();
    } else if (line.compare(i, 4, "null") == 0) {
      r.number[key] = NAN;
      i += 4;
    } else {
      const char* begin = line.c_str() + i;
      char* end = nullptr;
      const double v = std::strtod(begin, &end);
      if (end == begin) fail("not a value", "a number, a string or null");
      r.number[key] = v;
      i += static_cast<std::size_t>(end - begin);
    }
    skip();
    if (i < line.size() && line[i] == ',') {
      ++i;
      continue;
    }
    if (i < line.size() && line[i] == '}') break;
    fail("no ',' or '}'", ", or }");
  }
  return r;
}

std::vector<Result> parse_results(const std::string& text, const std::string& file) {
  std::vector<Result> out;
  std::size_t start = 0;
  int line = 0;
  while (start < text.size()) {
    std::size_t end = text.find('\n', start);
    if (end == std::string::npos) end = text.size();
    ++line;
    const std::string l = text.substr(start, end - start);
    start = end + 1;
    if (l.empty()) continue;
    out.push_back(parse_result_line(l, {file, line, 0}));
  }
  return out;
}

Result without_timing(Result r) {
  for (const char* k : {"seconds", "repeats", "ref_seconds"}) r.number.erase(k);
  return r;
}

}  // namespace maniac::accuracy
