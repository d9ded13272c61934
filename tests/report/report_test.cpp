// The report on 3 cycles: every file is there, the pictures decode as PNG
// (cairo) at the sizes drawn, report.html embeds every one of them and fetches
// nothing, the tables agree with the golden traces in traces/, and a failed or
// interrupted run leaves no report behind.
#include "sim/report/report.hpp"

#include <fmt/format.h>
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <functional>
#include <set>
#include <sstream>
#include <unistd.h>

#include "emulator/files/atomic_file.hpp"
#include "emulator/files/home.hpp"
#include "emulator/files/input_error.hpp"
#include "sim/programs/jacobian_program.hpp"
#include "sim/programs/trace.hpp"
#include "sim/report/document.hpp"
#include "sim/simulation.hpp"
#include "sim/report/figure_data.hpp"
#include "sim/report/canvas.hpp"
#include "sim/report/plot.hpp"
#include "sim/report/sections.hpp"
#include "sim/report/statements.hpp"
#include "tests/report/png_pixels.hpp"

namespace maniac::report {
namespace {

namespace fs = std::filesystem;

fs::path scratch(const std::string& what) {
  const fs::path dir = fs::temp_directory_path() / fmt::format("maniac-report-test-{}-{}", what, ::getpid());
  fs::remove_all(dir);
  return dir;
}


// The Document's table with a column so headed, and a row by its first cells.
const Block* table_headed(const Document& doc, const std::string& column) {
  for (const Block& b : doc.blocks)
    if (b.kind == Block::Kind::Table && std::find(b.header.begin(), b.header.end(), column) != b.header.end()) return &b;
  return nullptr;
}
std::size_t column_of(const Block& table, const std::string& column) {
  return static_cast<std::size_t>(std::find(table.header.begin(), table.header.end(), column) - table.header.begin());
}
std::vector<std::string> row_of(const Block& table, const std::vector<std::string>& first) {
  for (const auto& row : table.rows)
    if (std::equal(first.begin(), first.end(), row.begin())) return row;
  return {};
}

// The PNG's size as cairo decodes it; {-1, -1} when it does not decode.
std::pair<int, int> png_size(const std::string& bytes) {
  const Pixels px(bytes);
  return {px.width(), px.height()};
}

// How many of the PNG's pixels `is` takes; -1 when it does not decode.
int pixels_that(const std::string& bytes, const std::function<bool(Colour)>& is) { return Pixels(bytes).count(is); }

class ThreeCycles : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    dir_ = new fs::path(scratch("three"));
    ReportOptions o;
    o.out = dir_->string();
    o.cycles = 3;
    o.date = "2031-02-03 04:05 UTC";
    o.version = "9.8";
    o.commit = "0123456789ab";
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
  for (const ReportImage& im : r.images) expected.insert(im.name), expected.insert(csv_name(im.name));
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

// Every run and every reading of the robustness study is a job of one pool,
// the costliest first: the readings no longer wait for the last run (they ran
// after every run had ended, on their own threads), and each part is timed.
TEST_F(ThreeCycles, EveryPartIsAJobOfOnePoolAndTimed) {
  const std::vector<JobTime>& work = result_->work;
  int runs = 0, readings = 0, pictures = 0;
  double last_run_end = 0, first_reading_start = 1e300;
  for (const JobTime& t : work) {
    EXPECT_LE(t.start, t.end) << t.what;
    EXPECT_GE(t.cpu, 0.0) << t.what;
    if (t.what.rfind("robustness reading", 0) == 0) {
      ++readings;
      first_reading_start = std::min(first_reading_start, t.start);
    } else if (t.what.find(": ") != std::string::npos && t.what.find('(') != std::string::npos && t.what.rfind("the pictures", 0) != 0) {
      ++runs;
      last_run_end = std::max(last_run_end, t.end);
    } else if (t.what.rfind("the pictures", 0) == 0) {
      ++pictures;
    }
  }
  EXPECT_EQ(runs, 12);      // four programs' six scenes, two profiles
  EXPECT_EQ(readings, 12);  // the reduced study
  EXPECT_GE(pictures, 6);
  EXPECT_LT(first_reading_start, last_run_end);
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

// figure1.csv holds the figure's numbers and the band over the robustness
// study's readings, which contains the double reference (the default reading
// is one of them, run by the same code).
TEST_F(ThreeCycles, FigureOneCsvHoldsTheFigureAndItsBand) {
  std::istringstream csv(read_file((*dir_ / "figure1.csv").string()));
  std::string line;
  ASSERT_TRUE(std::getline(csv, line));
  EXPECT_EQ(line.rfind("cycle,t,problem1_emulator,problem1_double,problem2_emulator,problem2_double,problem1_band_low", 0), 0u) << line;
  int rows = 0;
  while (std::getline(csv, line)) {
    std::vector<std::string> cells;
    std::istringstream in(line);
    for (std::string cell; std::getline(in, cell, ',');) cells.push_back(cell);
    cells.resize(10);
    const int cycle = std::stoi(cells[0]);
    ASSERT_EQ(cycle, rows++);
    const Figure1Row& row = result_->figure1.at(static_cast<std::size_t>(cycle));
    if (cycle == 0) continue;
    EXPECT_DOUBLE_EQ(std::stod(cells[2]), std::stod(fmt::format("{:.9g}", row.ratio_emulated[0]))) << line;
    EXPECT_EQ(cells[6].empty(), cycle % 2 != 0) << line;  // the band's grid is every 1/8 of flow time: every 2 cycles
    if (cycle % 2 == 0) {
      for (int k : {0, 1}) {
        const double low = std::stod(cells[6 + 2 * k]), high = std::stod(cells[7 + 2 * k]);
        EXPECT_LE(low, row.ratio_double[k] * (1 + 1e-8)) << line;
        EXPECT_GE(high, row.ratio_double[k] * (1 - 1e-8)) << line;
        EXPECT_LT(low, high) << line;  // the readings do not all agree
      }
    }
  }
  EXPECT_EQ(rows, 4);  // cycles 0-3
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
  // The table shows those numbers: one row a program and scene, the profiles side by side.
  const Block* table = table_headed(result_->document, "maniac: min a cycle");
  ASSERT_NE(table, nullptr);
  const std::vector<std::string> row = row_of(*table, {"neighbour", "problem1"});
  ASSERT_FALSE(row.empty());
  EXPECT_EQ(row[2], "3");
  EXPECT_EQ(row[column_of(*table, "maniac: min a cycle")], num(timing_row(*result_, "neighbour", "problem1", "maniac").minutes, 3));
  EXPECT_EQ(row[column_of(*table, "ias: min a cycle")], num(timing_row(*result_, "neighbour", "problem1", "ias").minutes, 3));
}

// One table a quantity: the machine time a cycle and the time by section each
// once, every program and scene a row of it, every profile its columns.
TEST_F(ThreeCycles, OneTableAQuantityWithTheProfilesAsColumns) {
  int time_tables = 0, section_tables = 0;
  for (const Block& b : result_->document.blocks) {
    if (b.kind != Block::Kind::Table) continue;
    time_tables += std::find(b.header.begin(), b.header.end(), "maniac: min a cycle") != b.header.end();
    section_tables += std::find(b.header.begin(), b.header.end(), "section") != b.header.end();
  }
  EXPECT_EQ(time_tables, 1);
  EXPECT_EQ(section_tables, 1);
  const Block* table = table_headed(result_->document, "maniac: min a cycle");
  ASSERT_NE(table, nullptr);
  std::size_t pairs = 0;
  for (const TimingRow& t : result_->timing) pairs += t.profile == "maniac";
  EXPECT_EQ(table->rows.size(), pairs);
  for (const TimingRow& t : result_->timing) {
    const std::vector<std::string> row = row_of(*table, {t.program, t.scene});
    ASSERT_FALSE(row.empty()) << t.program << " " << t.scene;
    EXPECT_EQ(row[column_of(*table, t.profile + ": min a cycle")], num(t.minutes, 3)) << t.program << " " << t.profile;
    EXPECT_EQ(row[column_of(*table, t.profile + ": / reported")], num(t.minutes / t.reported, 3)) << t.program << " " << t.profile;
  }
  // The sections: the seconds a cycle of each profile's run, from its own ledger.
  const Block* sections = table_headed(result_->document, "maniac: s a cycle");
  ASSERT_NE(sections, nullptr);
  for (const ClassColumn& c : result_->classes) EXPECT_FALSE(c.seconds.empty());
  EXPECT_GE(sections->rows.size(), 8u);
}

// The first screen: the source cited, the run's date, version and commit, and
// the findings box, whose lines are the result's.
TEST_F(ThreeCycles, TheFirstScreenSaysWhoWhatWhenAndTheFindings) {
  const std::vector<Block>& b = result_->document.blocks;
  ASSERT_GE(b.size(), 4u);
  EXPECT_EQ(b[0].kind, Block::Kind::Heading);
  EXPECT_NE(b[0].text.find("Ulam-Pasta"), std::string::npos);
  for (const char* part : {"S. Ulam and J. Pasta", "Heuristic Studies in Problems of Mathematical Physics on High Speed Computing Machines",
                           "LA-1557 (1953)", "section 2"})
    EXPECT_NE(b[1].text.find(part), std::string::npos) << part;
  for (const char* part : {"2031-02-03 04:05 UTC", "maniac 9.8", "commit 0123456789ab", "--cycles 3"})
    EXPECT_NE(b[2].text.find(part), std::string::npos) << part << " in " << b[2].text;
  ASSERT_EQ(b[3].kind, Block::Kind::Box);
  EXPECT_EQ(b[3].lines, result_->findings);
  EXPECT_GE(result_->findings.size(), 4u);
  EXPECT_LE(result_->findings.size(), 6u);
  EXPECT_NE(result_->findings[0].find(num(result_->bands.at(0).low, 2)), std::string::npos) << result_->findings[0];
  // The glossary the front matter points to, in both renderings.
  const std::string html = read_file((*dir_ / "report.html").string());
  EXPECT_NE(html.find("<a href=\"#glossary\">"), std::string::npos);
  EXPECT_NE(html.find("<h2 id=\"glossary\">Glossary</h2>"), std::string::npos);
  for (const char* term : {"**order class**", "**add-type**", "**fetch**", "**profile**", "**read-around**", "**2J <= 0**", "**E1, E2**",
                           "**cycle**"})
    EXPECT_NE(result_->markdown.find(term), std::string::npos) << term;
}

// report.html can be shared alone: no path of the machine it was made on, no
// picture it does not carry, and a page that fits a small screen.
TEST_F(ThreeCycles, TheReportNamesNoAbsolutePathAndFetchesNoPicture) {
  const std::string html = read_file((*dir_ / "report.html").string());
  for (const std::string* text : {&html, static_cast<const std::string*>(&result_->markdown)}) {
    EXPECT_EQ(text->find(dir_->string()), std::string::npos);
    EXPECT_EQ(text->find(fs::temp_directory_path().string() + "/"), std::string::npos);
    EXPECT_EQ(text->find(home_path("")), std::string::npos);
  }
  for (std::size_t at = html.find("<img"); at != std::string::npos; at = html.find("<img", at + 1)) {
    const std::size_t src = html.find("src=\"", at);
    ASSERT_NE(src, std::string::npos);
    EXPECT_EQ(html.compare(src + 5, 22, "data:image/png;base64,"), 0) << html.substr(at, 80);
  }
  EXPECT_NE(html.find("<meta name=\"viewport\" content=\"width=device-width, initial-scale=1\">"), std::string::npos);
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

// The numbers behind every picture: a CSV beside each PNG, linked from
// report.md, holding what was drawn.
TEST_F(ThreeCycles, EveryPictureHasItsNumbersBesideIt) {
  for (const ReportImage& im : result_->images) {
    const std::string csv = read_file((*dir_ / csv_name(im.name)).string());
    EXPECT_GT(std::count(csv.begin(), csv.end(), '\n'), 1) << im.name;
    EXPECT_NE(result_->markdown.find("(" + csv_name(im.name) + ")"), std::string::npos) << im.name;
  }
  // figure1.csv is Figure 1's table with the band (FigureOneCsvHoldsTheFigureAndItsBand).
  // The gas picture's points: every point of each snapshot drawn (256 points, cycles 0 and 3).
  const std::string gas = read_file((*dir_ / "gas-problem1.csv").string());
  EXPECT_EQ(gas.rfind("cycle,point,x,y,vx,vy\n", 0), 0u);
  EXPECT_EQ(std::count(gas.begin(), gas.end(), '\n'), 1 + 2 * 256);
}

// Each gas picture's caption says what its sides and colours mean, from its
// program's frame: the Metropolis disks in their periodic box, in one colour
// (they carry no velocity: no speed scale in the picture), the neighbour
// scenes' vessel with its four mirror walls and the speed colours.
TEST_F(ThreeCycles, EachGasCaptionSaysWhatItsPictureShows) {
  const std::string& md = result_->markdown;
  const auto caption = [&](const std::string& png) {
    const std::size_t end = md.find("](" + png + ")");
    const std::size_t start = md.rfind("![", end);
    return end == std::string::npos || start == std::string::npos ? std::string() : md.substr(start, end - start);
  };
  const std::string metropolis = caption("gas-metropolis.png"), problem1 = caption("gas-problem1.png");
  EXPECT_NE(metropolis.find("all four periodic"), std::string::npos) << metropolis;
  EXPECT_NE(metropolis.find("no velocity"), std::string::npos) << metropolis;
  EXPECT_EQ(metropolis.find("speed"), std::string::npos) << metropolis;
  EXPECT_NE(problem1.find("all four mirror"), std::string::npos) << problem1;
  EXPECT_NE(problem1.find("coloured by its speed"), std::string::npos) << problem1;
  const auto yellow = [](Colour c) { return std::fabs(c.r - 0.993) < 0.04 && std::fabs(c.g - 0.906) < 0.04 && std::fabs(c.b - 0.144) < 0.04; };
  EXPECT_EQ(pixels_that(read_file((*dir_ / "gas-metropolis.png").string()), yellow), 0);  // no speed scale's top
  EXPECT_GT(pixels_that(read_file((*dir_ / "gas-problem1.png").string()), yellow), 0);
}

// A scene of one's own: run by the programs that take it, with its picture
// and rows; a program that refuses it says so in the report.
TEST(Report, AScenesOwnGetsItsPicturesAndTheRefusalsAreSaid) {
  const fs::path dir = scratch("own"), snaps = scratch("own-snapshots");
  ReportOptions o;
  o.out = dir.string();
  o.cycles = 2;
  o.profile = "maniac";
  o.scenes = {"problem2"};
  o.sets = {"name=mine", "walls.bottom=open"};
  o.snapshots = snaps.string();
  o.snapshot_every = 1;
  const ReportResult r = make_report(o);
  EXPECT_EQ(r.differing_words, 0u);
  EXPECT_TRUE(fs::is_regular_file(dir / "gas-mine.png"));
  EXPECT_TRUE(fs::is_regular_file(dir / "gas-mine.csv"));
  EXPECT_NE(r.markdown.find("`mine` (problem2, with --set name=mine --set walls.bottom=open): run by the"), std::string::npos);
  EXPECT_NE(r.markdown.find("refuses it: "), std::string::npos);  // the tight program takes no open wall
  EXPECT_TRUE(std::any_of(r.timing.begin(), r.timing.end(), [](const TimingRow& t) { return t.scene == "mine"; }));
  // Its points every cycle, and the report's own runs' too.
  for (int c = 0; c <= 2; ++c) EXPECT_TRUE(fs::is_regular_file(snaps / fmt::format("mine-neighbour-maniac_{:06}.vtp", c))) << c;
  EXPECT_TRUE(fs::is_regular_file(snaps / "problem1-neighbour-maniac.pvd"));
  // --set applies to one's own scenes only: without --scene it is refused.
  ReportOptions bad = o;
  bad.scenes.clear();
  bad.out = scratch("own-bad").string();
  EXPECT_THROW(make_report(bad), InputError);
  fs::remove_all(dir);
  fs::remove_all(snaps);
}

// A scene no program takes (a Euclidean ranking): its picture from the native reference, and why.
TEST(Report, ASceneNoProgramTakesIsDrawnFromTheNativeReference) {
  const fs::path dir = scratch("native-own");
  ReportOptions o;
  o.out = dir.string();
  o.cycles = 2;
  o.profile = "maniac";
  o.scenes = {"problem1"};
  o.sets = {"name=euc", "neighbours.metric=euclidean"};
  const ReportResult r = make_report(o);
  EXPECT_NE(r.markdown.find("`euc` (problem1, with --set name=euc --set neighbours.metric=euclidean): no historical program runs it"),
            std::string::npos);
  EXPECT_NE(r.markdown.find("refuses it: the neighbour program does not do this: metric = euclidean"), std::string::npos);
  EXPECT_NE(r.markdown.find("](gas-euc.png)"), std::string::npos);
  EXPECT_FALSE(std::any_of(r.timing.begin(), r.timing.end(), [](const TimingRow& t) { return t.scene == "euc"; }));
  // The picture's numbers are the native run's points.
  const sim::Scene scene = sim::load_scene(sim::resolve_scene_path("problem1"), o.sets);
  auto run = sim::make_simulation(scene);
  run->step();
  run->step();
  const sim::State s = run->state();
  const std::string csv = read_file((dir / "gas-euc.csv").string());
  EXPECT_NE(csv.find(fmt::format("\n2,17,{},{},{},{}\n", s.x[17], s.y[17], s.vx[17], s.vy[17])), std::string::npos);
  fs::remove_all(dir);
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

// A bad --out is refused before any run, in one plain line naming it.
TEST(Report, AnUnwritableOutIsRefusedBeforeAnyRun) {
  const auto refusal = [](const std::string& out) {
    ReportOptions o;
    o.out = out;
    o.cycles = 1;
    o.profile = "maniac";
    int calls = 0;
    o.progress = [&](double, const std::string&) { ++calls; };
    std::string what;
    try {
      make_report(o);
    } catch (const std::runtime_error& e) {
      what = e.what();
    }
    EXPECT_EQ(calls, 0) << out;
    return what;
  };
  EXPECT_EQ(refusal("/nonexistent-maniac/x/out"),
            "--out /nonexistent-maniac/x/out: the folder /nonexistent-maniac/x does not exist (expected the report's folder in one that does)");
  const fs::path file = scratch("a-file");
  write_file_atomically(file.string(), "x");
  EXPECT_EQ(refusal(file.string()), "--out " + file.string() + ": it is a file, not a folder (expected a folder the report can make or replace)");
  EXPECT_EQ(refusal((file / "out").string()), "--out " + (file / "out").string() + ": " + file.string() + " is not a folder (expected the report's folder in one)");
  fs::remove(file);
  EXPECT_EQ(refusal("/proc/maniac-out").rfind("--out /proc/maniac-out: cannot make a folder in /proc: ", 0), 0u);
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

// The findings box follows its numbers: each verdict turns when the number
// under it crosses, and each number shown is the one given.
TEST(Findings, FollowTheNumbers) {
  ReportResult r;
  r.timing = {{"neighbour", "problem1", "maniac", 100, 4.15, 3, 415},
              {"neighbour_tight", "problem1", "maniac", 100, 0.95, 3, 95},
              {"jacobian", "jacobian", "maniac", 71, 0.30, 2, 21},
              {"metropolis", "metropolis", "maniac", 100, 0.89, 3, 89}};
  r.bands = {{"problem1", "maniac", "neighbour_tight", "neighbour", 0.95, 4.15, 3, 2}};
  r.fit.profile = "maniac";
  r.fit.points.resize(4);
  r.fit.f_alone = 1.9, r.fit.rms_alone = 0.67, r.fit.f = 0.52, r.fit.c = 138, r.fit.rms = 0.12;
  Robustness rob;
  rob.runs.resize(20);
  rob.statements = {{"It starts positive: sidewise", "", ""}, {"Then downward.", "", ""}, {"It rises again", "", ""}, {"Regular (Figure 1)", "", ""}};
  rob.overall = {{20, 20}, {3, 20}, {0, 20}, {20, 20}};
  rob.findings = {{"time of the minimum", 2.0, 1.0, 3.0, ""}, {"the smallest E1/E2", 0.50, 0.49, 0.52, "dt"}};
  const auto line = [&](std::size_t k) { return findings_lines(r, rob, "maniac").at(k); };
  ASSERT_EQ(findings_lines(r, rob, "maniac").size(), 5u);
  EXPECT_NE(line(0).find("0.95 min (neighbour_tight) to 4.15 min (neighbour)"), std::string::npos) << line(0);
  EXPECT_NE(line(0).find("inside the band, 64% of the way"), std::string::npos) << line(0);
  r.bands[0].reported = 0.5;
  EXPECT_NE(line(0).find("below the band (the tightest program is 1.90 times"), std::string::npos) << line(0);
  r.bands[0].reported = 5;
  EXPECT_NE(line(0).find("above the band"), std::string::npos) << line(0);
  EXPECT_NE(line(1).find("jacobian (jacobian) 0.30 min a cycle against the reported 2 (6.7 times less)"), std::string::npos) << line(1);
  EXPECT_NE(line(1).find("metropolis (metropolis) 0.89 min"), std::string::npos) << line(1);
  EXPECT_EQ(line(1).find("neighbour_tight"), std::string::npos) << line(1);  // in the band's line already
  r.timing[2].minutes = 2.6;
  EXPECT_NE(line(1).find("2.60 min a cycle against the reported 2 (1.3 times more)"), std::string::npos) << line(1);
  // The verdicts are the readings' (fit_readings): the rms on the stated figures is shown, not judged alone.
  r.fit.alone = {0, 125, 125, 0.5, 0.8}, r.fit.shared = {125, 125, 125, 0.05, 0.14};
  r.fit.readings = "profile maniac, each figure within its rounding";
  EXPECT_NE(line(2).find("one speed factor for all does not fit (f = 1.90, rms residual 67.0%; 50.0% to 80.0%, fitting on 0 of 125 readings)"),
            std::string::npos) << line(2);
  EXPECT_NE(line(2).find("shared by all fits (f = 0.52, C = 2.30 min, rms residual 12.0%; 5.0% to 14.0%, fitting on 125 of 125 readings)"),
            std::string::npos) << line(2);
  EXPECT_NE(line(2).find("within 15% on every reading"), std::string::npos) << line(2);
  EXPECT_NE(line(2).find("the readings: profile maniac, each figure within its rounding."), std::string::npos) << line(2);
  r.fit.alone = {125, 125, 125, 0.05, 0.1}, r.fit.shared = {0, 125, 120, 0.2, 0.4};
  EXPECT_NE(line(2).find("one speed factor for all fits"), std::string::npos) << line(2);
  EXPECT_NE(line(2).find("shared by all does not fit (f = 0.52, C = 2.30 min, rms residual 12.0%; 20.0% to 40.0%, fitting on 0 of 125 "
                         "readings, 5 where a term is not positive)"),
            std::string::npos) << line(2);
  r.fit.rms = 0.155, r.fit.shared = {40, 125, 124, 0.08, 0.3};  // half a per cent over the tolerance on the stated figures
  EXPECT_NE(line(2).find("shared by all is undecided (f = 0.52, C = 2.30 min, rms residual 15.5%; 8.0% to 30.0%, fitting on 40 of 125 readings, 1 where"),
            std::string::npos) << line(2);
  EXPECT_NE(line(3).find("0 words differ over 4 runs."), std::string::npos) << line(3);
  r.differing_words = 7;
  EXPECT_NE(line(3).find("7 words differ"), std::string::npos) << line(3);
  EXPECT_NE(line(4).find("Over 20 readings"), std::string::npos) << line(4);
  EXPECT_NE(line(4).find("the smallest E1/E2 is 0.5 (from 0.49 to 0.52, 6% of it)"), std::string::npos) << line(4);
  EXPECT_NE(line(4).find("of its 4 statements about E1/E2, 2 hold on every reading (\"It starts positive\"; \"Regular (Figure 1)\"), 1 on some and 1 on none"), std::string::npos) << line(4);
  rob.findings[1].high = 9;
  EXPECT_NE(line(4).find("time of the minimum is 2"), std::string::npos) << line(4);
  rob.overall[2].pass = 20;
  EXPECT_NE(line(4).find("3 hold on every reading (\"It starts positive\"; \"It rises again\"; \"Regular (Figure 1)\"), 1 on some and 0 on none"),
            std::string::npos) << line(4);
  rob.overall = {{20, 20}, {0, 20}, {0, 20}, {0, 20}};
  EXPECT_NE(line(4).find("1 holds on every reading (\"It starts positive\"), 0 on some and 3 on none"), std::string::npos) << line(4);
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
  EXPECT_NE(html.find("<h1 id=\"title\">Title</h1>"), std::string::npos);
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
  // Figure 1's additions: a band, markers, a second x axis, a ceiling.
  LinePlot f{"t", "x", "y", {Series{"s", {0, 1, 2}, {0.1, 0.5, 3}, palette(0), false, true}}};
  f.shades.push_back({"band", {0, 1, 2}, {0, 0.2, 0.3}, {0.5, 0.9, 4}, palette(1)});
  f.x2_label = "t";
  f.x2_per_x = 0.0625;
  f.y_max = 1;
  EXPECT_EQ(png_size(render_png(f)), std::make_pair(f.width, f.height));
}

TEST(Plot, TickLabelsAreExactAtTheirStep) {
  // A step of 0.25 labelled with one decimal gave "0.2" and "0.8" for 0.25 and 0.75.
  EXPECT_EQ(tick_label(0.25, 0.25), "0.25");
  EXPECT_EQ(tick_label(0.75, 0.25), "0.75");
  EXPECT_EQ(tick_label(0.5, 0.25), "0.50");
  EXPECT_EQ(tick_label(7.5, 2.5), "7.5");
  EXPECT_EQ(tick_label(0.4, 0.2), "0.4");
  EXPECT_EQ(tick_label(40, 20), "40");
  EXPECT_EQ(tick_label(0, 0.25), "0");
  EXPECT_EQ(tick_label(4e8, 1e8), "4e+08");  // wider than the margin in fixed notation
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

// The report's own numbers (profile maniac, 100 cycles): the shared-cost fit
// is 15.5% rms on the figures as stated, half a per cent over the tolerance,
// which the report called "does not fit". Over the readings of the round 1953
// figures it fits on some and not on others: undecided, not a verdict.
TEST(SpeedFit, AVerdictOnAHairIsUndecided) {
  const std::vector<report::Run> runs = {timed_run("neighbour", 4.15 * 60), timed_run("neighbour-tight", 0.95 * 60), timed_run("jacobian", 0.36 * 60),
                                 timed_run("metropolis", 0.88 * 60)};
  SpeedFit fit = fit_speed(runs, "maniac");
  ASSERT_EQ(fit.points.size(), 4u);
  ASSERT_GT(fit.rms, kFitTolerance);          // the stated figures alone: just outside
  ASSERT_LT(fit.rms, kFitTolerance + 0.01);
  fit_readings(runs, {"maniac"}, fit);
  // Three figures (LA-1557's 3 minutes shared by the two neighbour programs,
  // its 2 minutes, Metropolis et al.'s 3 minutes), each at five places.
  EXPECT_EQ(fit.shared.readings, 125);
  EXPECT_EQ(fit.alone.readings, 125);
  EXPECT_LE(fit.shared.low, fit.rms);
  EXPECT_GE(fit.shared.high, fit.rms);
  EXPECT_GT(fit.shared.fits, 0);
  EXPECT_LT(fit.shared.fits, fit.shared.readings);
  EXPECT_EQ(fit.shared.word(), "is undecided");
  EXPECT_EQ(fit.alone.word(), "does not fit");  // 67%: no reading comes near
  EXPECT_GT(fit.alone.low, kFitTolerance);
  EXPECT_NE(fit.readings.find("profile maniac"), std::string::npos) << fit.readings;
  // The findings say so, with the range the verdict rests on.
  ReportResult r;
  r.fit = fit;
  const std::vector<std::string> lines = findings_lines(r, Robustness{}, "maniac");
  const auto line = std::find_if(lines.begin(), lines.end(), [](const std::string& l) { return l.find("reported minutes imply") != std::string::npos; });
  ASSERT_NE(line, lines.end());
  EXPECT_NE(line->find("shared by all is undecided (f = 0.20"), std::string::npos) << *line;
  EXPECT_EQ(line->find("shared by all does not fit"), std::string::npos) << *line;
  EXPECT_NE(line->find(fmt::format("fitting on {} of 125 readings", fit.shared.fits)), std::string::npos) << *line;
  // A second profile doubles the readings; a run under no profile asked adds none.
  std::vector<report::Run> both = runs;
  for (report::Run r2 : runs) r2.profile = "ias", r2.cycles_time = r2.cycles_time * 9 / 10, both.push_back(r2);
  fit_readings(both, {"maniac", "ias"}, fit);
  EXPECT_EQ(fit.shared.readings, 250);
  EXPECT_NE(fit.readings.find("profiles maniac and ias"), std::string::npos) << fit.readings;
  fit_readings(both, {"maniac"}, fit);
  EXPECT_EQ(fit.shared.readings, 125);
}

TEST(SpeedFit, AVerdictIsEveryReadingsOrNone) {
  FitVerdict v;
  EXPECT_EQ(v.word(), "is not judged");
  v.readings = 10;
  EXPECT_EQ(v.word(), "does not fit");
  v.fits = 1;
  EXPECT_EQ(v.word(), "is undecided");
  v.fits = 9;
  EXPECT_EQ(v.word(), "is undecided");
  v.fits = 10;
  EXPECT_EQ(v.word(), "fits");
  // Two programs cannot judge a two-term description: no reading fits.
  SpeedFit fit = fit_speed({timed_run("neighbour", 90), timed_run("jacobian", 60)}, "maniac");
  fit_readings({timed_run("neighbour", 90), timed_run("jacobian", 60)}, {"maniac"}, fit);
  EXPECT_EQ(fit.shared.readings, 25);
  EXPECT_EQ(fit.shared.possible, 0);
  EXPECT_EQ(fit.shared.word(), "does not fit");
  EXPECT_EQ(fit.alone.word(), "does not fit");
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

namespace maniac::report {
namespace {

// The pictures' cycles: 0, 12, 24, 36 and 100 as far as the run goes, and its
// last once (a 12-cycle report showed cycle 12 twice: "0, 12, 12").
TEST(SnapshotCycles, EachOnceAndTheRunsLast) {
  EXPECT_EQ(snapshot_cycles(12), (std::vector<int>{0, 12}));
  EXPECT_EQ(snapshot_cycles(3), (std::vector<int>{0, 3}));
  EXPECT_EQ(snapshot_cycles(50), (std::vector<int>{0, 12, 24, 36, 50}));
  EXPECT_EQ(snapshot_cycles(100), (std::vector<int>{0, 12, 24, 36, 100}));
  EXPECT_EQ(snapshot_cycles(150), (std::vector<int>{0, 12, 24, 36, 100}));
  EXPECT_EQ(snapshot_cycles(0), (std::vector<int>{0}));
}

}  // namespace
}  // namespace maniac::report
