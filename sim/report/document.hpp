// The report as data before it is text: headings, paragraphs, tables,
// figures, code and lists, each section's numbers already formatted into
// cells. One renderer writes it as Markdown (report.md), one as a
// self-contained HTML page (report.html); neither reads the other's output.
// Text may carry **bold**, `code` and [links](file); a link to #name goes to
// the heading whose text makes that name (lower case, blanks as '-').
#pragma once

#include <map>
#include <string>
#include <vector>

namespace maniac::report {

struct Block {
  enum class Kind { Heading, Paragraph, Table, Figure, Code, List, Box };
  Kind kind = Kind::Paragraph;
  int level = 0;                       // Heading: 1-3
  std::string text;                    // Heading, Paragraph; Figure: the caption
  std::string file;                    // Figure: the picture's file name
  std::vector<std::string> header;     // Table
  std::vector<bool> right;             // Table: right-aligned columns (numbers)
  std::vector<std::vector<std::string>> rows;  // Table
  std::vector<std::string> lines;      // Code, List, Box (its lines; `text` its title)
};

struct Document {
  std::string title;  // the HTML page's
  std::vector<Block> blocks;

  void heading(int level, std::string text);
  void paragraph(std::string text);
  // `align`: one character a column, 'l' or 'r'.
  Block& table(std::vector<std::string> header, const std::string& align);
  void row(std::vector<std::string> cells);  // to the last table
  void figure(std::string caption, std::string file);
  void code(std::vector<std::string> lines);
  void list(std::vector<std::string> items);
  void box(std::string title, std::vector<std::string> lines);  // a framed list: the findings
};

std::string anchor(const std::string& heading);  // the #name of a heading

std::string to_markdown(const Document& doc);
// `images`: file name -> PNG bytes, for every figure; throws std::runtime_error for one it lacks.
std::string to_html(const Document& doc, const std::map<std::string, std::string>& images);

std::string base64(const std::string& bytes);

}  // namespace maniac::report
