// The report on 3 cycles: every file is there, the pictures decode as PNG
// (cairo) at the sizes drawn, report.html embeds every one of them and fetches
// nothing, the tables agree with the golden traces in traces/, and a failed or
// interrupted run leaves no report behind.
#include "sim/report/report.hpp"

#include <cairo.h>
#include <fmt/format.h>
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <set>
#include <sstream>
#include <unistd.h>

#include "emulator/files/atomic_file.hpp"
#include "emulator/files/home.hpp"
#include "sim/programs/jacobian_program.hpp"
#include "sim/programs/trace.hpp"
#include "sim/report/document.hpp"
#include "sim/report/plot.hpp"
#include "sim/report/sections.hpp"

namespace maniac::report {
namespace {

namespace fs = std::filesystem;

fs::path scratch(const std::string& what) {
  const fs::path dir = fs::temp_directory_path() / fmt::format("maniac-report-test-{}-{}", what, ::getpid());
  fs::remove_all(dir);
  return dir;
}

std::string table_row(const std::string& md, const std::string& start) {
  std::istringstream in(md);
  for (std::string line; std::getline(in, line);)
    if (line.rfind(start, 0) == 0) return line;
  return "";
}

std::vector<std::string> cells_of(const std::string& row) {
  std::vector<std::string> cells;
  std::istringstream in(row.substr(1));
  for (std::string cell; std::getline(in, cell, '|');) cells.push_back(cell);
  return cells;
}

std::string three(double v) { return fmt::format("{:.3f}", v); }

// The PNG's size as cairo decodes it; {-1, -1} when it does not decode.
std::pair<int, int> png_size(const std::string& bytes) {
  struct Reader {
    const std::string* s;
    std::size_t at = 0;
  } reader{&bytes};
  const auto read = [](void* closure, unsigned char* data, unsigned int length) -> cairo_status_t {
    auto* r = static_cast<Reader*>(closure);
    if (r->at + length > r->s->size()) return CAIRO_STATUS_READ_ERROR;
    std::copy_n(r->s->data() + r->at, length, data);
    r->at += length;
    return CAIRO_STATUS_SUCCESS;
  };
  cairo_surface_t* s = cairo_image_surface_create_from_png_stream(read, &reader);
  std::pair<int, int> out{-1, -1};
  if (cairo_surface_status(s) == CAIRO_STATUS_SUCCESS) out = {cairo_image_surface_get_width(s), cairo_image_surface_get_height(s)};
  cairo_surface_destroy(s);
  return out;
}

class ThreeCycles : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    dir_ = new fs::path(scratch("three"));
    ReportOptions o;
    o.out = dir_->string();
    o.cycles = 3;
    shares_ = new std::vector<double>;
    o.progress = [](double share, const std::string&) { shares_->push_back(share); };
    result_ = new ReportResult(make_report(o));
  }
  static void TearDownTestSuite() {
    fs::remove_all(*dir_);
    delete dir_;
    delete result_;
    delete shares_;
  }
  static fs::path* dir_;
  static ReportResult* result_;
  static std::vector<double>* shares_;
};
fs::path* ThreeCycles::dir_ = nullptr;
ReportResult* ThreeCycles::result_ = nullptr;
std::vector<double>* ThreeCycles::shares_ = nullptr;

TEST_F(ThreeCycles, WritesEveryFileAndNothingElse) {
  const ReportResult& r = *result_;
  EXPECT_EQ(r.differing_words, 0u);
  EXPECT_FALSE(r.stopped);
  std::set<std::string> expected = {"report.md", "report.html"};
  for (const ReportImage& im : r.images) expected.insert(im.name);
  for (const char* name : {"figure1.png", "time-by-class.png", "time-by-section.png", "gas-problem1.png", "gas-problem2.png",
                           "gas-jacobian.png", "neighbour-changes.png", "deviation.png"})
    EXPECT_TRUE(expected.contains(name)) << name;
  std::set<std::string> found;
  for (const auto& e : fs::directory_iterator(*dir_)) found.insert(e.path().filename().string());
  EXPECT_EQ(found, expected);  // no temporary files left behind
  EXPECT_EQ(read_file((*dir_ / "report.md").string()), r.markdown);
  // The progress climbs to the whole.
  ASSERT_FALSE(shares_->empty());
  EXPECT_TRUE(std::is_sorted(shares_->begin(), shares_->end()));
  EXPECT_DOUBLE_EQ(shares_->back(), 1.0);
}

TEST_F(ThreeCycles, PicturesDecodeAtTheirSizes) {
  for (const ReportImage& im : result_->images) {
    const std::string png = read_file((*dir_ / im.name).string());
    const auto [w, h] = png_size(png);
    EXPECT_EQ(w, im.width) << im.name;
    EXPECT_EQ(h, im.height) << im.name;
    EXPECT_GT(w, 300) << im.name;
    EXPECT_GT(h, 300) << im.name;
    if (im.name == "figure1.png" || im.name == "time-by-class.png") {
      EXPECT_EQ(w, LinePlot{}.width) << im.name;
      EXPECT_EQ(h, LinePlot{}.height) << im.name;
    }
    // report.md shows or lists every picture.
    EXPECT_NE(result_->markdown.find("(" + im.name + ")"), std::string::npos) << im.name;
  }
}

TEST_F(ThreeCycles, HtmlEmbedsEveryPictureAndFetchesNothing) {
  const std::string html = read_file((*dir_ / "report.html").string());
  EXPECT_EQ(html.rfind("<!DOCTYPE html>", 0), 0u);
  for (const ReportImage& im : result_->images) {
    if (result_->markdown.find("](" + im.name + ")") == std::string::npos) continue;
    const std::string uri = "data:image/png;base64," + base64(read_file((*dir_ / im.name).string()));
    EXPECT_NE(html.find(uri), std::string::npos) << im.name << " is not inline";
  }
  std::size_t at = 0, sources = 0;
  while ((at = html.find("src=\"", at)) != std::string::npos) {
    EXPECT_EQ(html.compare(at + 5, 11, "data:image/"), 0) << html.substr(at, 60);
    ++sources, ++at;
  }
  EXPECT_GE(sources, 8u);
  for (const char* external : {"http://", "https://", "<link", "<script", "@import"})
    EXPECT_EQ(html.find(external), std::string::npos) << external;
  EXPECT_NE(html.find("<table>"), std::string::npos);
}

const TimingRow& timing_row(const ReportResult& r, const std::string& program, const std::string& scene, const std::string& profile) {
  for (const TimingRow& t : r.timing)
    if (t.program == program && t.scene == scene && t.profile == profile) return t;
  throw std::runtime_error("no timing row for " + program + " " + scene + " " + profile);
}

// The neighbour runs' E1/E2 and machine time per cycle (Figure 1's numbers)
// and the time table's mean and total, against traces/problem1.trace and problem2.trace.
TEST_F(ThreeCycles, NeighbourNumbersMatchTheTraces) {
  for (const auto& [scene, k] : {std::pair<std::string, int>{"problem1", 0}, {"problem2", 1}}) {
    const sim::Trace trace = sim::read_trace_file(home_path("traces/" + scene + ".trace"));
    ASSERT_EQ(trace.profile, "maniac");
    double sum = 0;
    for (int cycle = 1; cycle <= 3; ++cycle) {
      const sim::TraceLine& t = trace.lines.at(static_cast<std::size_t>(cycle));
      ASSERT_EQ(t.cycle, cycle);
      const Figure1Row& row = result_->figure1.at(static_cast<std::size_t>(cycle));
      ASSERT_EQ(row.cycle, cycle);
      const double e1 = std::ldexp(to_fraction(t.e1), 18), e2 = std::ldexp(to_fraction(t.e2), 18);
      EXPECT_DOUBLE_EQ(row.ratio_emulated[k], e1 / e2) << scene << " " << cycle;
      EXPECT_DOUBLE_EQ(row.seconds[k], static_cast<double>(t.time) / 1e9) << scene << " " << cycle;
      sum += static_cast<double>(t.time);
    }
    const TimingRow& row = timing_row(*result_, "neighbour", scene, "maniac");
    EXPECT_EQ(row.cycles, 3);
    EXPECT_DOUBLE_EQ(row.minutes, sum / 3 / 60e9) << scene;
    EXPECT_DOUBLE_EQ(row.total_minutes, sum / 60e9) << scene;
    EXPECT_EQ(row.reported, 3.0);
  }
  // The rendered table shows those numbers.
  EXPECT_NE(table_row(result_->markdown, "| neighbour | problem1 | maniac | 3 |"), "");
}

// The Jacobian run's cycle 1 (the "Where the time goes" total) and its time
// table row against the trace of the same run. Not traces/jacobian.trace: the
// Jacobian program's cycles depend on the run's length (the 100-cycle run's
// cycle 1 takes 117,360 orders, a 3-cycle run's 117,063), so the report on 3
// cycles is checked against the trace `maniac compare --write-trace` makes of
// a 3-cycle run; the 100-cycle file is checked by the default run (docs/results.md).
TEST_F(ThreeCycles, JacobianNumbersMatchItsTrace) {
  const sim::Scene scene = sim::load_scene(sim::resolve_scene_path("jacobian"));
  const sim::Trace trace = sim::make_trace(sim::compare_jacobian(scene, "maniac", 3));
  ASSERT_EQ(trace.lines.size(), 3u);
  ASSERT_EQ(trace.lines.front().cycle, 1);
  const ClassColumn* column = nullptr;
  for (const ClassColumn& c : result_->classes)
    if (c.run == "jacobian: jacobian (maniac)") column = &c;
  ASSERT_NE(column, nullptr);
  EXPECT_DOUBLE_EQ(column->total_seconds, static_cast<double>(trace.lines.front().time) / 1e9);
  double seconds = 0;
  for (double s : column->seconds) seconds += s;
  EXPECT_NEAR(seconds, column->total_seconds, 1e-9);
  double sum = 0;
  for (const sim::TraceLine& t : trace.lines) sum += static_cast<double>(t.time);
  const TimingRow& row = timing_row(*result_, "jacobian", "jacobian", "maniac");
  EXPECT_DOUBLE_EQ(row.minutes, sum / 3 / 60e9);
  EXPECT_EQ(row.reported, 2.0);
}

TEST(Report, AFailedRunLeavesNoFiles) {
  const fs::path dir = scratch("failed");
  ReportOptions o;
  o.out = dir.string();
  o.cycles = 2;
  o.profile = "no-such-profile";
  EXPECT_ANY_THROW(make_report(o));
  EXPECT_FALSE(fs::exists(dir));
}

TEST(Report, AnInterruptedRunLeavesNoFiles) {
  const fs::path dir = scratch("interrupted");
  ReportOptions o;
  o.out = dir.string();
  o.cycles = 3;
  o.profile = "maniac";
  int calls = 0;
  o.progress = [&](double share, const std::string&) {
    ++calls;
    if (share > 0.3) throw std::runtime_error("interrupted");
  };
  EXPECT_THROW(make_report(o), std::runtime_error);
  EXPECT_GT(calls, 0);
  EXPECT_FALSE(fs::exists(dir));
}

TEST(Report, AnUnwritableFolderIsAnError) {
  const fs::path file = scratch("file");
  write_file_atomically(file.string(), "not a folder");
  ReportOptions o;
  o.out = (file / "out").string();
  o.cycles = 1;
  o.profile = "maniac";
  EXPECT_ANY_THROW(make_report(o));
  EXPECT_EQ(read_file(file.string()), "not a folder");
  fs::remove(file);
}

TEST(Document, MarkdownAndHtmlFromTheSameBlocks) {
  Document doc;
  doc.title = "t";
  doc.heading(1, "Title");
  doc.paragraph("Some **bold** and `code` & <less>.");
  doc.table({"a", "b"}, "lr");
  doc.row({"1", "2"});
  doc.row({"", "3"});
  doc.code({"180 s = x"});
  doc.figure("A picture", "p.png");
  doc.list({"one", "[two](p.png)"});
  EXPECT_EQ(to_markdown(doc), "# Title\n\nSome **bold** and `code` & <less>.\n\n| a | b |\n|---|---:|\n| 1 | 2 |\n| | 3 |\n\n"
                              "    180 s = x\n\n![A picture](p.png)\n\n- one\n- [two](p.png)\n");
  const std::string html = to_html(doc, {{"p.png", "PNG"}});
  EXPECT_NE(html.find("<title>t</title>"), std::string::npos);
  EXPECT_NE(html.find("<h1>Title</h1>"), std::string::npos);
  EXPECT_NE(html.find("<strong>bold</strong>"), std::string::npos);
  EXPECT_NE(html.find("<code>code</code> &amp; &lt;less&gt;."), std::string::npos);
  EXPECT_NE(html.find("<tr><th>a</th><th class=\"r\">b</th></tr>"), std::string::npos);
  EXPECT_NE(html.find("<tr><td>1</td><td class=\"r\">2</td></tr>"), std::string::npos);
  EXPECT_NE(html.find("<pre>180 s = x\n</pre>"), std::string::npos);
  EXPECT_NE(html.find("src=\"data:image/png;base64,UE5H\""), std::string::npos);
  EXPECT_NE(html.find("<figcaption>A picture</figcaption>"), std::string::npos);
  EXPECT_NE(html.find("<li><a href=\"p.png\">two</a></li>"), std::string::npos);
  doc.figure("Missing", "missing.png");
  EXPECT_THROW(to_html(doc, {}), std::runtime_error);
  EXPECT_THROW(doc.row({"1"}), std::logic_error);  // the last block is no table
}

TEST(Plot, NiceTicksAndLogAxes) {
  const std::vector<double> t = nice_ticks(0, 1);
  ASSERT_FALSE(t.empty());
  EXPECT_DOUBLE_EQ(t.front(), 0);
  EXPECT_DOUBLE_EQ(t.back(), 1);
  LinePlot p{"t", "x", "y", {Series{"s", {0, 1, 2}, {0, 1e-6, 2e-3}, palette(0), false}}};
  EXPECT_EQ(png_size(render_png(p)), std::make_pair(p.width, p.height));
  p.log_y = true;
  EXPECT_EQ(png_size(render_png(p)), std::make_pair(p.width, p.height));
}

}  // namespace
}  // namespace maniac::report

namespace maniac::report {
namespace {

// A run of `program` whose cycles took `seconds` each.
Run timed_run(const std::string& program, double seconds) {
  Run r;
  r.program = &sim::historical_program(program);
  r.pc.program = program;
  r.scene_name = r.program->info().scenes.front();
  r.profile = "maniac";
  r.timed_cycles = r.cycles_counted = 2;
  r.cycles_time = static_cast<Nanoseconds>(2 * seconds * 1e9);
  return r;
}

TEST(SpeedFit, OneFactorAndAFactorWithACost) {
  // reported 180 s and 120 s; emulated 90 s and 60 s: f = 2 exactly, and C = 0.
  SpeedFit fit = fit_speed({timed_run("neighbour", 90), timed_run("jacobian", 60)}, "maniac");
  ASSERT_EQ(fit.points.size(), 2u);
  EXPECT_NEAR(fit.f_alone, 2.0, 1e-12);
  EXPECT_NEAR(fit.rms_alone, 0.0, 1e-12);
  EXPECT_NEAR(fit.f, 2.0, 1e-9);
  EXPECT_NEAR(fit.c, 0.0, 1e-6);
  // 180 = f 100 + C and 120 = f 40 + C: f = 1, C = 80; one factor alone cannot fit both.
  fit = fit_speed({timed_run("neighbour", 100), timed_run("jacobian", 40)}, "maniac");
  EXPECT_NEAR(fit.f, 1.0, 1e-9);
  EXPECT_NEAR(fit.c, 80.0, 1e-6);
  EXPECT_NEAR(fit.rms, 0.0, 1e-9);
  EXPECT_GT(fit.rms_alone, 0.1);
  // Runs under another profile are not in the fit.
  EXPECT_TRUE(fit_speed({timed_run("neighbour", 100)}, "ias").points.empty());
}

}  // namespace
}  // namespace maniac::report

namespace maniac::report {
namespace {

TEST(TimingBands, ProgramsOnOneSceneMakeABand) {
  const std::vector<TimingRow> rows = {{"neighbour", "problem1", "maniac", 3, 4.2, 3, 12.6},
                                       {"neighbour-tight", "problem1", "maniac", 3, 0.9, 3, 2.7},
                                       {"jacobian", "jacobian", "maniac", 3, 0.3, 2, 0.9},
                                       {"neighbour", "problem1", "ias", 3, 3.5, 3, 10.5}};
  const std::vector<TimingBand> bands = timing_bands(rows);
  ASSERT_EQ(bands.size(), 1u);  // one program alone on a scene and profile makes none
  EXPECT_EQ(bands[0].scene, "problem1");
  EXPECT_EQ(bands[0].profile, "maniac");
  EXPECT_EQ(bands[0].low_program, "neighbour-tight");
  EXPECT_EQ(bands[0].high_program, "neighbour");
  EXPECT_DOUBLE_EQ(bands[0].low, 0.9);
  EXPECT_DOUBLE_EQ(bands[0].high, 4.2);
}

}  // namespace
}  // namespace maniac::report
