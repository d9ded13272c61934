#include "sim/memory.hpp"

#include <fmt/format.h>
#include <sys/resource.h>
#include <unistd.h>

#include <algorithm>
#include <limits>

#include "emulator/files/input_error.hpp"
#include "sim/geometry.hpp"

namespace maniac::sim {

double bytes_needed(const Scene& s, std::size_t points) {
  const double n = static_cast<double>(points);
  const double images = static_cast<double>(make_geometry(s).image_count);
  double per_point = 8.0 * 8;                 // x, y, vx, vy, fx, fy and the positions at the last choice
  per_point += 2.0 * 4 * s.neighbours;        // the chosen lists, this cycle's and the first
  if (s.precision != Precision::Modern) per_point += 4.0 * s.candidates;  // the candidate lists
  if (s.precision == Precision::Fixed40) per_point += 6.0 * 8 + images * (8.0 * 2 + 4 * 2);  // words; the site table and grid
  return n * per_point;
}

double bytes_available() {
  double available = static_cast<double>(sysconf(_SC_PHYS_PAGES)) * static_cast<double>(sysconf(_SC_PAGESIZE));
  if (!(available > 0)) available = std::numeric_limits<double>::infinity();
  for (const int resource : {RLIMIT_AS, RLIMIT_DATA}) {
    rlimit limit{};
    if (getrlimit(resource, &limit) == 0 && limit.rlim_cur != RLIM_INFINITY) available = std::min(available, static_cast<double>(limit.rlim_cur));
  }
  return available;
}

void check_fits(const Scene& s, std::size_t points) { check_fits(s, points, bytes_available()); }

void check_fits(const Scene& s, std::size_t points, double have) {
  const double need = bytes_needed(s, points);
  if (need <= have) return;
  const double gib = 1024.0 * 1024.0 * 1024.0;
  const bool candidates = s.precision != Precision::Modern;
  const bool at_candidates = candidates && s.candidates_line > 0;
  const Location where{s.file, at_candidates ? s.candidates_line : s.expected_points_line, at_candidates ? s.candidates_column : 0};
  throw InputError(where,
                   fmt::format("{} points{} need at least {:.1f} GiB for their lists, more than the {:.1f} GiB this process may take", points,
                               candidates ? fmt::format(" with {} candidates each", s.candidates) : std::string(), need / gib, have / gib),
                   candidates ? "fewer points (a larger gas.spacing) or fewer candidates" : "fewer points (a larger gas.spacing)");
}

}  // namespace maniac::sim
