// The bad-input catalogue (tests/bad-input/cases.toml): every malformed file
// is given to the real `maniac` binary by the command a user would type, and
// must give exactly its message on stderr and its exit code, and leave the
// folder it ran in as it found it: no new file, no temporary file, an existing
// output file unchanged. One test per case (ctest -R BadInput).
#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <toml++/toml.h>

#include "emulator/files/atomic_file.hpp"
#include "tests/process.hpp"

namespace maniac {
namespace {

namespace fs = std::filesystem;

const fs::path kCatalogue = MANIAC_TEST_DATA;
constexpr const char* kExisting = "existing.out";  // an output file that must survive a failed command
constexpr const char* kExistingText = "written before the command\n";

struct Case {
  std::string file;  // relative to the catalogue; empty for a case of the command line alone
  std::string name;  // the test's name when there is no file
  std::vector<std::string> copies;  // catalogue files copied into the folder: the command must leave them as they were
  std::vector<std::string> args;
  int exit = 0;
  std::string stderr_text;
};

void PrintTo(const Case& c, std::ostream* os) { *os << (c.file.empty() ? c.name : c.file); }

std::string replace_all(std::string s, const std::string& from, const std::string& to) {
  for (size_t at = 0; (at = s.find(from, at)) != std::string::npos; at += to.size()) s.replace(at, from.size(), to);
  return s;
}

// How the command names the file: through a link in its folder named after
// the file's own folder ("images/empty.img", "bad/missing_comma.mas").
std::string shown_name(const Case& c) {
  const fs::path p = c.file;
  return (p.parent_path().filename() / p.filename()).string();
}

std::vector<Case> load_cases() {
  std::vector<Case> cases;
  const toml::table t = toml::parse_file((kCatalogue / "cases.toml").string());
  for (const auto& node : *t["case"].as_array()) {
    const toml::table& c = *node.as_table();
    Case k;
    k.file = c["file"].value_or(std::string());
    k.name = c["name"].value_or(std::string());
    if (const auto* copies = c["copy"].as_array())
      for (const auto& f : *copies) k.copies.push_back(f.value_or(std::string()));
    for (const auto& a : *c["args"].as_array()) k.args.push_back(a.value_or(std::string()));
    k.exit = c["exit"].value_or(-1);
    if (auto from = c["stderr_file"].value<std::string>()) k.stderr_text = read_file((kCatalogue / *from).string());
    else k.stderr_text = c["stderr"].value_or(std::string());
    cases.push_back(std::move(k));
  }
  return cases;
}

std::vector<std::string> listing(const fs::path& dir) {
  std::vector<std::string> names;
  for (const auto& e : fs::directory_iterator(dir)) names.push_back(e.path().filename().string());
  std::sort(names.begin(), names.end());
  return names;
}

class BadInput : public ::testing::TestWithParam<Case> {};

TEST_P(BadInput, ExactMessageAndExitCodeAndNoOutput) {
  const Case& c = GetParam();
  const fs::path dir = fs::path(::testing::TempDir()) / ("bad-input-" + std::to_string(::getpid()));
  fs::remove_all(dir);
  fs::create_directories(dir);
  // Every format's folder, and the case's own, linked in; one existing output.
  for (const auto& e : fs::directory_iterator(kCatalogue))
    if (e.is_directory()) fs::create_directory_symlink(e.path(), dir / e.path().filename());
  if (!c.file.empty()) {
    const fs::path own = fs::weakly_canonical(kCatalogue / c.file).parent_path();
    if (!fs::exists(fs::symlink_status(dir / own.filename()))) fs::create_directory_symlink(own, dir / own.filename());
  }
  write_file_atomically((dir / kExisting).string(), kExistingText);
  for (const auto& f : c.copies) fs::copy_file(kCatalogue / f, dir / fs::path(f).filename());
  const auto before = listing(dir);

  std::vector<std::string> args{MANIAC_BINARY};
  for (const auto& a : c.args) args.push_back(replace_all(a, "{file}", shown_name(c)));
  const testing::Ended e = testing::run_program(dir.string(), args);

  EXPECT_EQ(e.signal, 0) << "killed by a signal (a crash)";
  EXPECT_EQ(e.code, c.exit) << e.err;
  EXPECT_EQ(e.err, replace_all(c.stderr_text, "{file}", shown_name(c)));
  EXPECT_EQ(listing(dir), before) << "the command left a file behind";
  EXPECT_EQ(read_file((dir / kExisting).string()), kExistingText) << "the command changed an existing output file";
  for (const auto& f : c.copies)
    EXPECT_EQ(read_file((dir / fs::path(f).filename()).string()), read_file((kCatalogue / f).string()))
        << "the command changed its input " << f;
  fs::remove_all(dir);
}

std::string test_name(const ::testing::TestParamInfo<Case>& info) {
  std::string name = info.param.file.empty() ? info.param.name : info.param.file;
  for (char& ch : name)
    if (!std::isalnum(static_cast<unsigned char>(ch))) ch = '_';
  return name.substr(name.find_first_not_of('_'));
}

INSTANTIATE_TEST_SUITE_P(Catalogue, BadInput, ::testing::ValuesIn(load_cases()), test_name);

// Every file in the catalogue's format folders has its case, and every case its file.
TEST(BadInputCatalogue, EveryFileHasItsCase) {
  std::vector<std::string> files, listed;
  for (const auto& folder : fs::directory_iterator(kCatalogue))
    if (folder.is_directory() && folder.path().filename() != "good")
      for (const auto& f : fs::directory_iterator(folder.path()))
        files.push_back(fs::relative(f.path(), kCatalogue).string());
  for (const Case& c : load_cases()) {
    if (c.file.empty()) {
      EXPECT_FALSE(c.name.empty()) << "a case without a file needs a name";
      continue;
    }
    listed.push_back(c.file);
    EXPECT_TRUE(fs::exists(kCatalogue / c.file)) << c.file;
  }
  std::sort(files.begin(), files.end());
  std::sort(listed.begin(), listed.end());
  for (const auto& f : files) EXPECT_TRUE(std::binary_search(listed.begin(), listed.end(), f)) << f << " has no case";
  EXPECT_GE(files.size(), 40u);
}

}  // namespace
}  // namespace maniac
