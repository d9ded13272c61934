// SIMH's `attach` and `detach`: a device bound to a file of the host for the
// rest of the session (docs/monitor.md, "Devices").
//
// - tape: the file is read as `load tape` does; detach takes the tape out
//   (the reader is then at its end).
// - printer: what the printer prints from now on goes to the file. It is
//   written through an AtomicStream, so a reader sees the whole printout or
//   none: it appears at detach or when the session ends, never half-printed.
// - drum: the file is loaded (a file that does not exist yet is a fresh, blank
//   drum) and the drum is written back to it, whole, at detach or at the
//   session's end: as a SIMH disk, what the program wrote stays. `attach -r`
//   leaves the file as it is (`load drum` is the same).
#include <fmt/format.h>

#include <algorithm>
#include <filesystem>
#include <utility>

#include "emulator/console/monitor.hpp"
#include "emulator/drum.hpp"

namespace maniac::monitor {

namespace {

std::string device_named(Args& a) {
  const std::string d = a.next("a device: tape, printer or drum");
  for (const char* known : {"tape", "printer", "drum"})
    if (same_word(d, known)) return known;
  a.fail(fmt::format("expected a device (tape, printer or drum), got \"{}\"", d));
}

}  // namespace

void Monitor::sync_printer() {
  if (!printer_file_.is_open()) return;
  const std::string& printed = m_->printer.output;
  if (printed.size() < printer_sent_) printer_sent_ = 0;  // cleared by something not announced: take it all
  printer_file_.write(std::string_view(printed).substr(printer_sent_));
  printer_sent_ = printed.size();
}

void Monitor::cmd_attach(Args& a) {
  const bool read_only = a.accept("-r");
  const std::string device = device_named(a);
  const std::string path = a.next("a file");
  a.expect_end();
  if (read_only && device != "drum") a.fail("-r (read only) applies to the drum: a tape is only read, a printer only written");
  if (!attached_to(device).empty()) print(detach(device));
  if (device == "tape") {
    load_file(path, "tape");
    tape_file_ = path;
  } else if (device == "printer") {
    printer_file_ = AtomicStream(path);  // checks the folder takes a new file
    printer_sent_ = m_->printer.output.size();
    print(fmt::format("attached the printer to {}: what it prints from now on, the file whole at detach\n", path));
  } else {
    if (!read_only) check_writable(path);
    if (std::filesystem::exists(path)) {
      load_file(path, "drum");
    } else {
      if (read_only) a.fail(fmt::format("no file {} to read the drum from", path));
      m_->drum.words.assign(m_->drum.words.size(), 0);
      print(fmt::format("a blank drum, written to the new file {} at detach\n", path));
    }
    drum_file_ = path;
    drum_read_only_ = read_only;
  }
}

void Monitor::cmd_detach(Args& a) {
  if (a.accept("all")) {
    a.expect_end();
    std::string out;
    for (const char* d : {"tape", "printer", "drum"})
      if (!attached_to(d).empty()) out += detach(d);
    print(out.empty() ? "nothing is attached\n" : out);
    return;
  }
  const std::string device = device_named(a);
  a.expect_end();
  if (attached_to(device).empty()) a.fail(fmt::format("the {} is not attached to a file", device));
  print(detach(device));
}

std::string Monitor::detach(std::string_view device) {
  if (device == "tape") {
    const std::string path = std::exchange(tape_file_, {});
    m_->tape = Tape{};
    return fmt::format("detached the tape ({}): the reader is empty\n", path);
  }
  if (device == "printer") {
    sync_printer();
    const std::string path = printer_file_.path();
    AtomicStream file = std::move(printer_file_);
    printer_file_ = AtomicStream();
    file.commit();  // throws naming the file: nothing half-written is left
    return fmt::format("detached the printer: {} written\n", path);
  }
  const std::string path = std::exchange(drum_file_, {});
  if (drum_read_only_) return fmt::format("detached the drum ({}, read only: the file is unchanged)\n", path);
  save_drum(path, m_->drum);
  const auto used = std::count_if(m_->drum.words.begin(), m_->drum.words.end(), [](Word w) { return w != 0; });
  return fmt::format("detached the drum: {} written ({} nonzero words)\n", path, used);
}

std::string Monitor::attached_to(std::string_view device) const {
  if (device == "tape") return tape_file_;
  if (device == "printer") return printer_file_.is_open() ? printer_file_.path() : std::string();
  if (device == "drum") return drum_file_;
  return {};
}

}  // namespace maniac::monitor
