#include "sim/accuracy/jobs.hpp"

#include <fmt/format.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <csignal>
#include <cstring>
#include <filesystem>
#include <map>
#include <set>
#include <stdexcept>

#include "emulator/files/atomic_file.hpp"

extern char** environ;

namespace maniac::jobs {

namespace {

constexpr const char* kShellSpecial = "$`*?;|&<>()#~{}[]!";

bool needs_quotes(const std::string& w) {
  if (w.empty()) return true;
  return std::any_of(w.begin(), w.end(), [](char c) {
    return c == ' ' || c == '\t' || c == '\'' || c == '"' || c == '\\' || std::strchr(kShellSpecial, c) != nullptr;
  });
}

}  // namespace

std::vector<std::string> split_command(const std::string& line, const Location& where) {
  std::vector<std::string> words;
  std::string word;
  bool in_word = false;
  auto fail = [&](std::size_t at, const std::string& what, const std::string& expected) {
    throw InputError({where.file, where.line, static_cast<int>(at) + 1}, what, expected);
  };
  for (std::size_t i = 0; i < line.size(); ++i) {
    const char c = line[i];
    if (c == ' ' || c == '\t') {
      if (in_word) words.push_back(word);
      word.clear();
      in_word = false;
    } else if (c == '\'') {
      const std::size_t end = line.find('\'', i + 1);
      if (end == std::string::npos) fail(i, "unterminated '", "a closing '");
      word += line.substr(i + 1, end - i - 1);
      in_word = true;
      i = end;
    } else if (c == '"') {
      std::size_t j = i + 1;
      for (; j < line.size() && line[j] != '"'; ++j) {
        if (line[j] == '\\' && j + 1 < line.size() && (line[j + 1] == '"' || line[j + 1] == '\\')) ++j;
        else if (line[j] == '$' || line[j] == '`') fail(j, fmt::format("'{}' inside double quotes", line[j]), "plain text (nothing is expanded)");
        word += line[j];
      }
      if (j >= line.size()) fail(i, "unterminated \"", "a closing \"");
      in_word = true;
      i = j;
    } else if (c == '\\' || std::strchr(kShellSpecial, c) != nullptr) {
      fail(i, fmt::format("unquoted '{}'", c), "plain words, or quote it");
    } else {
      word += c;
      in_word = true;
    }
  }
  if (in_word) words.push_back(word);
  return words;
}

std::string format_command(const std::vector<std::string>& args) {
  std::string out;
  for (const auto& a : args) {
    if (!out.empty()) out += ' ';
    if (!needs_quotes(a)) {
      out += a;
      continue;
    }
    out += '\'';
    for (char c : a) out += c == '\'' ? std::string("'\"'\"'") : std::string(1, c);
    out += '\'';
  }
  return out;
}

std::vector<Job> parse_job_list(const std::string& text, const std::string& file) {
  std::vector<Job> jobs;
  std::map<std::string, int> outputs;  // result file -> line
  std::size_t start = 0;
  int line = 0;
  while (start < text.size()) {
    std::size_t end = text.find('\n', start);
    if (end == std::string::npos) end = text.size();
    Job job;
    job.line = ++line;
    job.text = text.substr(start, end - start);
    // A list written on Windows: "--out x.jsonl\r" would name a result file
    // that merge never finds.
    if (!job.text.empty() && job.text.back() == '\r') job.text.pop_back();
    start = end + 1;
    const Location where{file, job.line, 0};
    job.args = split_command(job.text, where);
    if (job.args.empty()) throw InputError(where, "blank line", "one job a line (line N is array task N)");
    if (job.args[0] != "maniac") throw InputError({file, job.line, 1}, fmt::format("'{}' is not maniac", job.args[0]), "a line starting with maniac");
    for (std::size_t i = 1; i < job.args.size(); ++i) {
      if ((job.args[i] == "--out" || job.args[i] == "-o") && i + 1 < job.args.size()) job.out = job.args[i + 1];
      else if (job.args[i].rfind("--out=", 0) == 0) job.out = job.args[i].substr(6);
    }
    if (job.out.empty()) throw InputError(where, "no --out", "--out RESULT_FILE: the job's result file");
    const auto [it, fresh] = outputs.emplace(job.out, job.line);
    if (!fresh) throw InputError(where, fmt::format("result file {} is also written by line {}", job.out, it->second), "one result file per job");
    jobs.push_back(std::move(job));
  }
  return jobs;
}

std::vector<Job> read_job_list(const std::string& path) {
  std::string text;
  try {
    text = read_file(path);
  } catch (const UnreadableFile& e) {
    throw InputError({path, 0, 0}, e.reason(), "a readable job list");
  }
  return parse_job_list(text, path);
}

void write_job_list(const std::string& path, const std::vector<std::vector<std::string>>& commands) {
  std::string text;
  for (const auto& c : commands) text += format_command(c) + "\n";
  write_file_atomically(path, text);
}

std::string own_program() {
  std::error_code ec;
  const auto p = std::filesystem::read_symlink("/proc/self/exe", ec);
  if (ec) throw std::runtime_error("cannot find this program's own path (/proc/self/exe): " + ec.message());
  return p.string();
}

namespace {

pid_t spawn_job(const Job& job, const std::string& program) {
  std::vector<std::string> args = job.args;
  args[0] = program;
  std::vector<char*> argv;
  for (auto& a : args) argv.push_back(a.data());
  argv.push_back(nullptr);
  pid_t pid = 0;
  const int rc = posix_spawn(&pid, program.c_str(), nullptr, nullptr, argv.data(), environ);
  if (rc != 0) throw std::runtime_error(fmt::format("cannot start {}: {}", program, std::strerror(rc)));
  return pid;
}

int exit_status(int status) {
  if (WIFEXITED(status)) return WEXITSTATUS(status);
  if (WIFSIGNALED(status)) return 128 + WTERMSIG(status);
  return 1;
}

}  // namespace

int run_job(const Job& job, const std::string& program) {
  const pid_t pid = spawn_job(job, program);
  int status = 0;
  while (waitpid(pid, &status, 0) < 0)
    if (errno != EINTR) throw std::runtime_error(std::string("waitpid: ") + std::strerror(errno));
  return exit_status(status);
}

namespace {

volatile std::sig_atomic_t g_pool_signal = 0;
extern "C" void on_pool_signal(int s) { g_pool_signal = s; }

// While the pool runs, SIGINT and SIGTERM to the pool alone (not its process
// group) are passed on to its jobs; waitpid is then interrupted (no
// SA_RESTART), and the pool waits for its jobs to end before it does.
class PoolSignals {
 public:
  PoolSignals() {
    g_pool_signal = 0;
    struct sigaction sa {};
    sa.sa_handler = on_pool_signal;
    sigemptyset(&sa.sa_mask);
    sigaction(SIGINT, &sa, &int_);
    sigaction(SIGTERM, &sa, &term_);
  }
  ~PoolSignals() {
    sigaction(SIGINT, &int_, nullptr);
    sigaction(SIGTERM, &term_, nullptr);
  }

 private:
  struct sigaction int_ {}, term_ {};
};

}  // namespace

PoolResult run_jobs(const std::vector<Job>& jobs, const PoolOptions& options) {
  const std::string program = options.program.empty() ? own_program() : options.program;
  const int workers = std::max(1, options.workers);
  // Every job's result folder is made before any job starts, as a Slurm task
  // or parallel would need it too: one that cannot be made stops the pool
  // with nothing running.
  for (const Job& job : jobs) {
    const std::filesystem::path parent = std::filesystem::path(job.out).parent_path();
    std::error_code ec;
    if (!parent.empty() && !std::filesystem::create_directories(parent, ec) && ec)
      throw std::runtime_error(fmt::format("line {}: cannot make the folder {} of {}: {}", job.line, parent.string(), job.out, ec.message()));
  }
  PoolResult result;
  std::map<pid_t, const Job*> running;
  const PoolSignals signals;
  // No job outlives the pool: on a failure or a signal the running jobs are
  // told to stop (SIGTERM, or the signal the pool got) and waited for.
  const auto stop_all = [&](int sig) {
    for (const auto& [pid, job] : running) ::kill(pid, sig);
    int status = 0;
    while (!running.empty()) {
      const pid_t pid = waitpid(-1, &status, 0);
      if (pid > 0) running.erase(pid);
      else if (errno != EINTR) break;
    }
  };
  auto say = [&](const std::string& s) {
    if (options.log) options.log(s);
  };
  auto reap_one = [&] {
    int status = 0;
    pid_t pid = -1;
    while ((pid = waitpid(-1, &status, 0)) < 0) {
      if (errno != EINTR) throw std::runtime_error(std::string("waitpid: ") + std::strerror(errno));
      if (g_pool_signal != 0) return;
    }
    const auto it = running.find(pid);
    if (it == running.end()) return;  // not one of ours
    const Job& job = *it->second;
    running.erase(it);
    const int code = exit_status(status);
    if (code == 0 && std::filesystem::exists(job.out)) {
      ++result.ran;
      say(fmt::format("done  line {}: {}", job.line, job.out));
    } else {
      ++result.failed;
      const std::string why = code == 0 ? "exit code 0 but no result file" : fmt::format("exit code {}", code);
      result.failures.push_back(fmt::format("line {}: {}: {}", job.line, why, job.text));
      say(fmt::format("FAIL  line {}: {}", job.line, why));
    }
  };
  try {
    for (const Job& job : jobs) {
      if (g_pool_signal != 0) break;
      if (options.resume && std::filesystem::exists(job.out)) {
        ++result.skipped;
        continue;
      }
      while (static_cast<int>(running.size()) >= workers && g_pool_signal == 0) reap_one();
      if (g_pool_signal != 0) break;
      running.emplace(spawn_job(job, program), &job);
    }
    while (!running.empty() && g_pool_signal == 0) reap_one();
  } catch (...) {
    stop_all(SIGTERM);
    throw;
  }
  if (g_pool_signal != 0) {
    result.interrupted = true;
    stop_all(g_pool_signal);
  }
  return result;
}

std::vector<std::string> result_files(const std::string& dir, const std::string& skip) {
  namespace fs = std::filesystem;
  if (!fs::is_directory(dir)) throw std::runtime_error(dir + " is not a folder");
  std::vector<std::string> names;
  const fs::path skip_path = skip.empty() ? fs::path() : fs::weakly_canonical(skip);
  for (const auto& e : fs::directory_iterator(dir)) {
    if (!e.is_regular_file() || e.path().extension() != ".jsonl") continue;
    if (!skip.empty() && fs::weakly_canonical(e.path()) == skip_path) continue;
    names.push_back(e.path().filename().string());
  }
  std::sort(names.begin(), names.end());
  for (auto& n : names) n = (fs::path(dir) / n).string();
  if (names.empty()) throw std::runtime_error("no result files (*.jsonl) in " + dir + ": nothing to merge");
  return names;
}

std::string merge_results(const std::string& dir, const std::string& skip) {
  std::string out;
  for (const auto& path : result_files(dir, skip)) {
    const std::string text = read_file(path);
    if (!text.empty() && text.back() != '\n') throw std::runtime_error(path + " does not end in a newline: a half-written result?");
    out += text;
  }
  return out;
}

}  // namespace maniac::jobs
