#include "emulator/files/outputs.hpp"

#include <fcntl.h>
#include <stdio.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <filesystem>
#include <set>
#include <stdexcept>

namespace maniac {

namespace {
bool same_file(const std::string& a, const std::string& b) {
  std::error_code ec;
  if (std::filesystem::equivalent(a, b, ec)) return true;
  // Neither may exist yet (two outputs): compare the names they would have.
  const auto wa = std::filesystem::weakly_canonical(a, ec);
  if (ec) return false;
  const auto wb = std::filesystem::weakly_canonical(b, ec);
  return !ec && wa == wb;
}
bool is_device(const std::string& path) {
  std::error_code ec;
  const auto status = std::filesystem::status(path, ec);
  return std::filesystem::exists(status) && !std::filesystem::is_regular_file(status) &&
         !std::filesystem::is_directory(status);
}
}  // namespace

void Outputs::check(const std::string& path) {
  if (path.empty()) return;
  check_writable(path);
  if (is_device(path)) return;  // /dev/stdout may well be named twice
  for (const std::string& in : inputs_)
    if (!in.empty() && same_file(path, in))
      throw std::runtime_error("cannot write " + path + ": it is the input " + in + " (expected an output that is not an input)");
  for (const std::string& out : checked_)
    if (same_file(path, out)) throw std::runtime_error("cannot write " + path + ": it is named twice as an output (as " + out + ")");
  checked_.push_back(path);
}

AtomicStream& Outputs::stream(const std::string& path) {
  check(path);
  return streams_.emplace_back(path);
}

void Outputs::put(const std::string& path, std::string contents) {
  if (!path.empty()) staged_.emplace_back(path, std::move(contents));
}

void Outputs::commit() {
  // Every temporary file is written and flushed before any is renamed; one
  // that fails takes them all away (each AtomicStream removes its own).
  for (auto& [path, contents] : staged_) {
    AtomicStream& s = streams_.emplace_back(path);
    s.write(contents);
    contents = std::string();
  }
  staged_.clear();
  try {
    for (AtomicStream& s : streams_) s.prepare();
    for (AtomicStream& s : streams_) s.publish();
  } catch (...) {
    streams_.clear();  // each removes its temporary file
    throw;
  }
  streams_.clear();
}

void make_output_folder(const std::string& dir, bool with_parents) {
  namespace fs = std::filesystem;
  std::error_code ec;
  if (fs::is_directory(dir, ec)) return;
  fs::path target = fs::path(dir).lexically_normal();
  if (target.filename().empty()) target = target.parent_path();  // "snap/"
  // The first part of the path that is not a folder names the reason.
  for (fs::path p = target; !p.empty(); p = p.parent_path()) {
    if (fs::exists(fs::symlink_status(p, ec)) && !fs::is_directory(p, ec))
      throw std::runtime_error("cannot make the folder " + dir + ": " + p.string() + " is not a folder (expected a folder or nothing there)");
    if (!p.has_parent_path() || p.parent_path() == p) break;
  }
  const fs::path parent = target.has_parent_path() ? target.parent_path() : fs::path(".");
  if (!with_parents && !fs::is_directory(parent, ec))
    throw std::runtime_error("cannot make the folder " + dir + ": the folder " + parent.string() +
                             " does not exist (expected a new folder inside an existing one: make " + parent.string() + " first)");
  if (!(with_parents ? fs::create_directories(target, ec) : fs::create_directory(target, ec)) && ec)
    throw std::runtime_error("cannot make the folder " + dir + ": " + ec.message());
}

namespace {

// The checks of a folder to be replaced: the names of its parent and itself,
// whether it exists; throws what a user is told.
struct FolderToReplace {
  std::filesystem::path target, name, parent;
  bool exists = false;
};

FolderToReplace folder_to_replace(const std::string& dir, const std::function<bool(const std::string&)>& ours) {
  namespace fs = std::filesystem;
  std::error_code ec;
  FolderToReplace f;
  f.target = fs::path(dir).lexically_normal();
  f.name = f.target.filename();
  if (f.name.empty() || f.name == "." || f.name == "..")
    throw std::runtime_error("cannot write the folder " + dir + ": name a folder of its own (such as out)");
  f.parent = f.target.has_parent_path() ? f.target.parent_path() : fs::path(".");
  f.exists = fs::exists(fs::symlink_status(f.target, ec));
  if (f.exists) {
    if (!fs::is_directory(fs::symlink_status(f.target, ec)))
      throw std::runtime_error("cannot write the folder " + dir + ": it is a file (or a link), not a folder");
    for (const auto& e : fs::directory_iterator(f.target, ec))
      if (!ours(e.path().filename().string()))
        throw std::runtime_error("cannot replace the folder " + dir + ": it holds " + e.path().filename().string() +
                                 ", which this command does not write (expected an empty folder or one it wrote)");
  }
  return f;
}

}  // namespace

void check_replaceable_folder(const std::string& dir, const std::function<bool(const std::string&)>& ours) {
  const FolderToReplace f = folder_to_replace(dir, ours);
  // The new folder is made beside the old one: its parent must take it.
  std::error_code ec;
  const std::string parent = f.parent.string();
  if (!std::filesystem::exists(f.parent, ec))
    throw std::runtime_error("cannot write the folder " + dir + ": the folder " + parent +
                             " does not exist (expected a new folder inside an existing one: make " + parent + " first)");
  if (!std::filesystem::is_directory(f.parent, ec))
    throw std::runtime_error("cannot write the folder " + dir + ": " + parent + " is not a folder");
  if (::access(f.parent.c_str(), W_OK | X_OK) != 0)
    throw std::runtime_error("cannot write the folder " + dir + ": " + parent + " takes no new folder (" + std::strerror(errno) + ")");
}

void replace_folder(const std::string& dir, const std::vector<std::pair<std::string, std::string>>& files,
                    const std::function<bool(const std::string&)>& ours) {
  namespace fs = std::filesystem;
  std::error_code ec;
  std::set<std::string> names;
  for (const auto& [file, contents] : files) names.insert(file);
  const FolderToReplace f =
      folder_to_replace(dir, [&](const std::string& name) { return names.count(name) != 0 || (ours && ours(name)); });
  const fs::path& target = f.target;
  const fs::path& name = f.name;
  const fs::path& parent = f.parent;
  const bool exists = f.exists;
  // The new folder, beside the old one so that the rename stays on one file system.
  std::string fresh = (parent / (name.string() + ".new.XXXXXX")).string();
  if (::mkdtemp(fresh.data()) == nullptr) {
    check_writable((parent / name).string());  // names the reason in the user's terms
    throw std::runtime_error("cannot make a folder beside " + dir + ": " + std::strerror(errno));
  }
  try {
    for (const auto& [file, contents] : files) write_file_atomically((fs::path(fresh) / file).string(), contents);
    ::chmod(fresh.c_str(), 0755);
    if (!exists) {
      if (::rename(fresh.c_str(), target.c_str()) != 0) throw std::runtime_error("cannot rename " + fresh + " to " + dir + ": " + std::strerror(errno));
    } else if (::renameat2(AT_FDCWD, fresh.c_str(), AT_FDCWD, target.c_str(), RENAME_EXCHANGE) != 0) {
      // A file system without the exchange: the old folder is moved aside
      // first; a kill between the two renames leaves it as DIR.old.*.
      std::string old = (parent / (name.string() + ".old.XXXXXX")).string();
      if (::mkdtemp(old.data()) == nullptr || ::rename(target.c_str(), old.c_str()) != 0 ||
          ::rename(fresh.c_str(), target.c_str()) != 0)
        throw std::runtime_error("cannot replace the folder " + dir + ": " + std::strerror(errno));
      fresh = old;
    }
  } catch (...) {
    fs::remove_all(fresh, ec);
    throw;
  }
  if (exists) fs::remove_all(fresh, ec);  // now the old report
  const int fd = ::open(parent.c_str(), O_RDONLY | O_DIRECTORY | O_CLOEXEC);
  if (fd >= 0) {
    ::fsync(fd);
    ::close(fd);
  }
}

}  // namespace maniac
