// report.html: the report's Markdown (the subset report.md uses: headings,
// paragraphs, tables, images, indented code, lists, **bold**, `code`,
// [links](x)) as one self-contained page, every picture inline as a base64
// data URI, a small style sheet, nothing fetched from elsewhere.
#pragma once

#include <map>
#include <string>

namespace maniac::report {

// `images`: file name -> PNG bytes, for every ![caption](name) in the text.
// Throws std::runtime_error for an image the map does not have.
std::string markdown_to_html(const std::string& markdown, const std::map<std::string, std::string>& images, const std::string& title);

std::string base64(const std::string& bytes);

}  // namespace maniac::report
