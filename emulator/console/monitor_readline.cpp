// The monitor's console: readline for editing, history and completion of
// command names (and each command's keywords), and Ctrl-C that stops a run
// between orders or, at the prompt, abandons the line.
#include <fmt/format.h>
#include <readline/history.h>
#include <readline/readline.h>
#include <unistd.h>

#include <csignal>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <iostream>
#include <sstream>
#include <string>

#include "emulator/console/monitor.hpp"

namespace maniac::monitor {

namespace {

std::vector<std::string> completion_words;

char* next_completion(const char* text, int state) {
  static std::size_t index;
  if (state == 0) index = 0;
  const std::size_t length = std::strlen(text);
  while (index < completion_words.size()) {
    const std::string& w = completion_words[index++];
    if (w.compare(0, length, text) == 0) return strdup(w.c_str());
  }
  return nullptr;
}

char** complete(const char* text, int start, int) {
  rl_attempted_completion_over = 1;  // no file names unless asked for below
  const std::string line(rl_line_buffer, static_cast<std::size_t>(start));
  const auto first_end = line.find_first_of(" \t");
  if (line.find_first_not_of(" \t") == std::string::npos) {
    completion_words = Monitor::command_names();
  } else {
    const auto begin = line.find_first_not_of(" \t");
    std::string command = line.substr(begin, first_end == std::string::npos ? std::string::npos : first_end - begin);
    command = command.substr(0, command.find('/'));
    completion_words = Monitor::keywords(command);
    const std::string_view named = Monitor::command_named(command);
    if (named == "load" || named == "save" || named == "restore" || named == "trace" || named == "attach" || named == "do") {
      rl_attempted_completion_over = 0;  // and file names
      // After the device or kind (attach tape |, load image |) only a file name can come.
      std::istringstream words(line);
      std::string word;
      int before = 0;
      while (words >> word) ++before;
      if (before >= 2 && word != "-r" && (named == "attach" || named == "load" || named == "save")) completion_words.clear();
      if (completion_words.empty()) return nullptr;
    }
  }
  return rl_completion_matches(text, next_completion);
}

int on_signal_event() {
  if (g_prompt_interrupt) {
    g_prompt_interrupt = 0;
    // Abandon the line and give a fresh prompt (readline goes on reading).
    rl_replace_line("", 0);
    rl_crlf();
    rl_on_new_line();
    rl_redisplay();
  }
  return 0;
}

std::string history_file() {
  const char* home = std::getenv("HOME");
  return home ? std::string(home) + "/.maniac_monitor_history" : std::string();
}

}  // namespace

int Monitor::interact() {
  interactive_ = true;
  struct sigaction sa {};
  sa.sa_handler = monitor_on_interrupt;
  sigemptyset(&sa.sa_mask);
  struct sigaction previous {};
  sigaction(SIGINT, &sa, &previous);  // no SA_RESTART: readline sees the interrupted read
  rl_catch_signals = 0;
  rl_signal_event_hook = on_signal_event;
  rl_attempted_completion_function = complete;
  rl_readline_name = "maniac";
  const std::string hist = history_file();
  if (!hist.empty()) read_history(hist.c_str());
  print("MANIAC I monitor: `help` lists the commands, Ctrl-D leaves.\n");
  int code = 0;
  for (;;) {
    out_.flush();
    g_prompt_interrupt = 0;
    char* raw = readline("maniac> ");
    if (raw == nullptr) {
      print("\n");
      break;
    }
    std::string line(raw);
    std::free(raw);
    if (line.find_first_not_of(" \t") == std::string::npos) continue;
    add_history(line.c_str());
    if (execute(line) == Outcome::Quit) {
      code = quit_code_;
      break;
    }
  }
  if (!hist.empty()) {
    write_history(hist.c_str());
    history_truncate_file(hist.c_str(), 1000);
  }
  sigaction(SIGINT, &previous, nullptr);
  interactive_ = false;
  return code;
}

}  // namespace maniac::monitor
