#include "sim/report/document.hpp"

#include <cctype>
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
.box { border: 2px solid #99a; background: #f6f7fb; padding: .2em 1em; margin: 1em 0; }
.box ul { padding-left: 1.2em; }
.scroll { overflow-x: auto; }
@media (max-width: 640px) { body { font-size: 14px; margin: 1em auto; padding: 0 .6em; } table { font-size: 12px; } }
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

void Document::heading(int level, std::string text) {
  Block b;
  b.kind = Block::Kind::Heading;
  b.level = level;
  b.text = std::move(text);
  blocks.push_back(std::move(b));
}

void Document::paragraph(std::string text) {
  Block b;
  b.text = std::move(text);
  blocks.push_back(std::move(b));
}

Block& Document::table(std::vector<std::string> header, const std::string& align) {
  if (align.size() != header.size()) throw std::logic_error("a table's alignment names every column");
  Block b;
  b.kind = Block::Kind::Table;
  b.header = std::move(header);
  for (char c : align) b.right.push_back(c == 'r');
  blocks.push_back(std::move(b));
  return blocks.back();
}

void Document::row(std::vector<std::string> cells) {
  if (blocks.empty() || blocks.back().kind != Block::Kind::Table || cells.size() != blocks.back().header.size())
    throw std::logic_error("a row belongs to a table of as many columns");
  blocks.back().rows.push_back(std::move(cells));
}

void Document::figure(std::string caption, std::string file) {
  Block b;
  b.kind = Block::Kind::Figure;
  b.text = std::move(caption);
  b.file = std::move(file);
  blocks.push_back(std::move(b));
}

void Document::code(std::vector<std::string> lines) {
  Block b;
  b.kind = Block::Kind::Code;
  b.lines = std::move(lines);
  blocks.push_back(std::move(b));
}

void Document::box(std::string title, std::vector<std::string> lines) {
  Block b;
  b.kind = Block::Kind::Box;
  b.text = std::move(title);
  b.lines = std::move(lines);
  blocks.push_back(std::move(b));
}

std::string anchor(const std::string& heading) {
  std::string out;
  for (char c : heading) {
    if (std::isalnum(static_cast<unsigned char>(c))) out += static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
    else if ((c == ' ' || c == '-') && !out.empty() && out.back() != '-') out += '-';
  }
  while (!out.empty() && out.back() == '-') out.pop_back();
  return out;
}

void Document::list(std::vector<std::string> items) {
  Block b;
  b.kind = Block::Kind::List;
  b.lines = std::move(items);
  blocks.push_back(std::move(b));
}

namespace {

std::string markdown_row(const std::vector<std::string>& cells) {
  std::string out = "|";
  for (const std::string& c : cells) out += c.empty() ? " |" : " " + c + " |";
  return out + "\n";
}

}  // namespace

std::string to_markdown(const Document& doc) {
  std::string md;
  for (std::size_t i = 0; i < doc.blocks.size(); ++i) {
    const Block& b = doc.blocks[i];
    if (i > 0) md += "\n";
    switch (b.kind) {
      case Block::Kind::Heading: md += std::string(static_cast<std::size_t>(b.level), '#') + " " + b.text + "\n"; break;
      case Block::Kind::Paragraph: md += b.text + "\n"; break;
      case Block::Kind::Figure: md += "![" + b.text + "](" + b.file + ")\n"; break;
      case Block::Kind::Table: {
        md += markdown_row(b.header);
        md += "|";
        for (bool r : b.right) md += r ? "---:|" : "---|";
        md += "\n";
        for (const auto& row : b.rows) md += markdown_row(row);
        break;
      }
      case Block::Kind::Code:
        for (const std::string& l : b.lines) md += "    " + l + "\n";
        break;
      case Block::Kind::List:
        for (const std::string& l : b.lines) md += "- " + l + "\n";
        break;
      case Block::Kind::Box:
        md += "> **" + b.text + "**\n>\n";
        for (const std::string& l : b.lines) md += "> - " + l + "\n";
        break;
    }
  }
  return md;
}

std::string to_html(const Document& doc, const std::map<std::string, std::string>& images) {
  std::string body;
  for (const Block& b : doc.blocks) {
    switch (b.kind) {
      case Block::Kind::Heading: {
        const std::string h = std::to_string(b.level);
        body += "<h" + h + " id=\"" + anchor(b.text) + "\">" + inline_markup(b.text) + "</h" + h + ">\n";
        break;
      }
      case Block::Kind::Paragraph: body += "<p>" + inline_markup(b.text) + "</p>\n"; break;
      case Block::Kind::Figure: {
        const auto it = images.find(b.file);
        if (it == images.end()) throw std::runtime_error("report.html: no picture " + b.file);
        body += "<figure><img alt=\"" + escape(b.text) + "\" src=\"data:image/png;base64," + base64(it->second) + "\"><figcaption>" +
                inline_markup(b.text) + "</figcaption></figure>\n";
        break;
      }
      case Block::Kind::Table: {
        body += "<div class=\"scroll\"><table>\n";
        const auto row = [&](const std::vector<std::string>& cells, const char* tag) {
          body += "<tr>";
          for (std::size_t c = 0; c < cells.size(); ++c)
            body += std::string("<") + tag + (b.right[c] ? " class=\"r\"" : "") + ">" + inline_markup(cells[c]) + "</" + tag + ">";
          body += "</tr>\n";
        };
        row(b.header, "th");
        for (const auto& r : b.rows) row(r, "td");
        body += "</table></div>\n";
        break;
      }
      case Block::Kind::Code:
        body += "<pre>";
        for (const std::string& l : b.lines) body += escape(l) + "\n";
        body += "</pre>\n";
        break;
      case Block::Kind::List:
        body += "<ul>\n";
        for (const std::string& l : b.lines) body += "<li>" + inline_markup(l) + "</li>\n";
        body += "</ul>\n";
        break;
      case Block::Kind::Box:
        body += "<div class=\"box\"><p><strong>" + inline_markup(b.text) + "</strong></p>\n<ul>\n";
        for (const std::string& l : b.lines) body += "<li>" + inline_markup(l) + "</li>\n";
        body += "</ul></div>\n";
        break;
    }
  }
  return "<!DOCTYPE html>\n<html lang=\"en\">\n<head>\n<meta charset=\"utf-8\">\n"
         "<meta name=\"viewport\" content=\"width=device-width, initial-scale=1\">\n<title>" + escape(doc.title) + "</title>\n<style>" + kStyle +
         "</style>\n</head>\n<body>\n" + body + "</body>\n</html>\n";
}

}  // namespace maniac::report
