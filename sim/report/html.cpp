#include "sim/report/html.hpp"

#include <sstream>
#include <stdexcept>
#include <vector>

namespace maniac::report {

namespace {

std::string escape(const std::string& s) {
  std::string out;
  for (char c : s) {
    switch (c) {
      case '&': out += "&amp;"; break;
      case '<': out += "&lt;"; break;
      case '>': out += "&gt;"; break;
      case '"': out += "&quot;"; break;
      default: out += c;
    }
  }
  return out;
}

// **bold**, `code` and [text](target) within a line; the rest escaped.
std::string inline_markup(const std::string& s) {
  std::string out;
  bool bold = false;
  for (std::size_t i = 0; i < s.size();) {
    if (s.compare(i, 2, "**") == 0) {
      out += bold ? "</strong>" : "<strong>";
      bold = !bold;
      i += 2;
    } else if (s[i] == '`' && s.find('`', i + 1) != std::string::npos) {
      const std::size_t end = s.find('`', i + 1);
      out += "<code>" + escape(s.substr(i + 1, end - i - 1)) + "</code>";
      i = end + 1;
    } else if (s[i] == '[' && s.find("](", i) != std::string::npos && s.find(')', s.find("](", i)) != std::string::npos) {
      const std::size_t mid = s.find("](", i), end = s.find(')', mid);
      const std::string target = s.substr(mid + 2, end - mid - 2);
      // A link to a file of the report stays a name beside the page; nothing is fetched from elsewhere.
      out += "<a href=\"" + escape(target) + "\">" + inline_markup(s.substr(i + 1, mid - i - 1)) + "</a>";
      i = end + 1;
    } else {
      out += escape(std::string(1, s[i]));
      ++i;
    }
  }
  if (bold) out += "</strong>";
  return out;
}

std::vector<std::string> cells(const std::string& row) {
  std::vector<std::string> out;
  std::string cur;
  for (std::size_t i = 1; i < row.size(); ++i) {
    if (row[i] == '|') {
      out.push_back(cur);
      cur.clear();
    } else {
      cur += row[i];
    }
  }
  for (std::string& c : out) {
    const auto a = c.find_first_not_of(' '), b = c.find_last_not_of(' ');
    c = a == std::string::npos ? "" : c.substr(a, b - a + 1);
  }
  return out;
}

const char* kStyle = R"(
body { font: 15px/1.5 system-ui, -apple-system, "Segoe UI", sans-serif; color: #222; max-width: 1180px; margin: 2em auto; padding: 0 1.2em; }
h1 { font-size: 1.7em; border-bottom: 2px solid #ccd; padding-bottom: .2em; }
h2 { font-size: 1.3em; margin-top: 2em; border-bottom: 1px solid #dde; }
h3 { font-size: 1.1em; }
table { border-collapse: collapse; margin: .8em 0; font-size: 13px; }
th, td { border: 1px solid #ccd; padding: 3px 8px; vertical-align: top; }
th { background: #eef0f6; }
tr:nth-child(even) td { background: #f8f9fc; }
td.r, th.r { text-align: right; font-variant-numeric: tabular-nums; }
code, pre { font-family: ui-monospace, "DejaVu Sans Mono", monospace; font-size: 13px; background: #f3f3f6; }
pre { padding: .6em .9em; overflow-x: auto; }
figure { margin: 1.2em 0; }
figure img { max-width: 100%; border: 1px solid #dde; }
figcaption { font-size: 13px; color: #555; }
)";

}  // namespace

std::string base64(const std::string& bytes) {
  static const char* digits = "ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789+/";
  std::string out;
  out.reserve((bytes.size() + 2) / 3 * 4);
  for (std::size_t i = 0; i < bytes.size(); i += 3) {
    const std::size_t left = bytes.size() - i;
    std::uint32_t v = static_cast<unsigned char>(bytes[i]) << 16;
    if (left > 1) v |= static_cast<unsigned char>(bytes[i + 1]) << 8;
    if (left > 2) v |= static_cast<unsigned char>(bytes[i + 2]);
    out += digits[(v >> 18) & 63];
    out += digits[(v >> 12) & 63];
    out += left > 1 ? digits[(v >> 6) & 63] : '=';
    out += left > 2 ? digits[v & 63] : '=';
  }
  return out;
}

std::string markdown_to_html(const std::string& md, const std::map<std::string, std::string>& images, const std::string& title) {
  std::vector<std::string> lines;
  {
    std::istringstream in(md);
    for (std::string l; std::getline(in, l);) lines.push_back(l);
  }
  std::string body;
  std::string paragraph;
  const auto flush = [&] {
    if (!paragraph.empty()) body += "<p>" + inline_markup(paragraph) + "</p>\n";
    paragraph.clear();
  };
  for (std::size_t i = 0; i < lines.size(); ++i) {
    const std::string& l = lines[i];
    if (l.empty()) {
      flush();
    } else if (l[0] == '#') {
      flush();
      const std::size_t level = l.find_first_not_of('#');
      body += "<h" + std::to_string(level) + ">" + inline_markup(l.substr(level + 1)) + "</h" + std::to_string(level) + ">\n";
    } else if (l.rfind("![", 0) == 0 && l.find("](") != std::string::npos && l.back() == ')') {
      flush();
      const std::size_t mid = l.find("](");
      const std::string caption = l.substr(2, mid - 2), name = l.substr(mid + 2, l.size() - mid - 3);
      const auto it = images.find(name);
      if (it == images.end()) throw std::runtime_error("report.html: no picture " + name);
      body += "<figure><img alt=\"" + escape(caption) + "\" src=\"data:image/png;base64," + base64(it->second) + "\"><figcaption>" +
              inline_markup(caption) + "</figcaption></figure>\n";
    } else if (l[0] == '|') {
      flush();
      std::vector<std::string> rows;
      while (i < lines.size() && !lines[i].empty() && lines[i][0] == '|') rows.push_back(lines[i++]);
      --i;
      std::vector<bool> right;
      if (rows.size() > 1)
        for (const std::string& c : cells(rows[1])) right.push_back(!c.empty() && c.back() == ':');
      body += "<table>\n";
      for (std::size_t r = 0; r < rows.size(); ++r) {
        if (r == 1) continue;  // the alignment row
        const std::vector<std::string> cs = cells(rows[r]);
        const char* tag = r == 0 ? "th" : "td";
        body += "<tr>";
        for (std::size_t c = 0; c < cs.size(); ++c)
          body += std::string("<") + tag + (c < right.size() && right[c] ? " class=\"r\"" : "") + ">" + inline_markup(cs[c]) + "</" + tag + ">";
        body += "</tr>\n";
      }
      body += "</table>\n";
    } else if (l.rfind("    ", 0) == 0) {
      flush();
      body += "<pre>";
      while (i < lines.size() && lines[i].rfind("    ", 0) == 0) body += escape(lines[i++].substr(4)) + "\n";
      --i;
      body += "</pre>\n";
    } else if (l.rfind("- ", 0) == 0) {
      flush();
      body += "<ul>\n";
      while (i < lines.size() && lines[i].rfind("- ", 0) == 0) body += "<li>" + inline_markup(lines[i++].substr(2)) + "</li>\n";
      --i;
      body += "</ul>\n";
    } else {
      paragraph += (paragraph.empty() ? "" : " ") + l;
    }
  }
  flush();
  return "<!DOCTYPE html>\n<html lang=\"en\">\n<head>\n<meta charset=\"utf-8\">\n<title>" + escape(title) + "</title>\n<style>" + kStyle +
         "</style>\n</head>\n<body>\n" + body + "</body>\n</html>\n";
}

}  // namespace maniac::report
