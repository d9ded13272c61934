// Runs the real `maniac` binary as a user would: in a folder of its own, with
// its arguments, its output captured outside that folder (so the folder shows
// exactly the files the command made), and its end seen as an exit code or a
// signal. Shared by the bad-input catalogue and the checkpoint tests.
#pragma once

#include <fcntl.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cstdlib>
#include <fstream>
#include <sstream>
#include <stdexcept>
#include <string>
#include <vector>

namespace maniac::testing {

struct Ended {
  int code = -1;   // the exit code, or -1 when a signal ended it
  int signal = 0;  // the signal that ended it, or 0
  std::string out, err;
};

class Program {
 public:
  // Starts `args` (args[0] the binary) in `dir`.
  Program(const std::string& dir, const std::vector<std::string>& args) {
    char out_name[] = "/tmp/maniac-test-out.XXXXXX", err_name[] = "/tmp/maniac-test-err.XXXXXX";
    const int out = ::mkstemp(out_name), err = ::mkstemp(err_name);
    if (out < 0 || err < 0) throw std::runtime_error("cannot make capture files");
    out_ = out_name;
    err_ = err_name;
    pid_ = ::fork();
    if (pid_ < 0) throw std::runtime_error("cannot fork");
    if (pid_ == 0) {
      if (::chdir(dir.c_str()) != 0) ::_exit(127);
      const int null = ::open("/dev/null", O_RDONLY);
      ::dup2(null, 0);
      ::dup2(out, 1);
      ::dup2(err, 2);
      std::vector<char*> argv;
      for (const auto& a : args) argv.push_back(const_cast<char*>(a.c_str()));
      argv.push_back(nullptr);
      ::execv(argv[0], argv.data());
      ::_exit(127);
    }
    ::close(out);
    ::close(err);
  }
  ~Program() {
    if (pid_ > 0 && !waited_) {
      ::kill(pid_, SIGKILL);
      wait();
    }
    ::unlink(out_.c_str());
    ::unlink(err_.c_str());
  }
  Program(const Program&) = delete;
  Program& operator=(const Program&) = delete;

  void signal(int s) const { ::kill(pid_, s); }
  bool running() {
    if (waited_) return false;
    if (::waitpid(pid_, &status_, WNOHANG) != pid_) return true;
    waited_ = true;
    return false;
  }
  Ended wait() {
    Ended e;
    if (!waited_) ::waitpid(pid_, &status_, 0);
    waited_ = true;
    if (WIFEXITED(status_)) e.code = WEXITSTATUS(status_);
    if (WIFSIGNALED(status_)) e.signal = WTERMSIG(status_);
    e.out = slurp(out_);
    e.err = slurp(err_);
    return e;
  }

 private:
  static std::string slurp(const std::string& path) {
    std::ifstream in(path, std::ios::binary);
    std::ostringstream s;
    s << in.rdbuf();
    return s.str();
  }
  pid_t pid_ = -1;
  int status_ = 0;
  bool waited_ = false;
  std::string out_, err_;
};

inline Ended run_program(const std::string& dir, const std::vector<std::string>& args) { return Program(dir, args).wait(); }

}  // namespace maniac::testing
