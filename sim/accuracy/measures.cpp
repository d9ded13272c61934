#include "sim/accuracy/measures.hpp"

#include <algorithm>
#include <cmath>
#include <fmt/format.h>

namespace maniac::accuracy {

Functionals functionals_of(const sim::State& s, double e1, double e2, double energy, double length_scale) {
  Functionals f;
  const double n = static_cast<double>(s.size());
  f.e1 = e1 / n;
  f.e2 = e2 / n;
  f.ratio = e2 != 0 ? e1 / e2 : NAN;
  f.energy = energy / n;
  double sx = 0, sy = 0;
  for (std::size_t i = 0; i < s.size(); ++i) {
    sx += s.x[i];
    sy += s.y[i];
  }
  const double cx = sx / n, cy = sy / n;
  double mxx = 0, myy = 0;
  for (std::size_t i = 0; i < s.size(); ++i) {
    mxx += (s.x[i] - cx) * (s.x[i] - cx);
    myy += (s.y[i] - cy) * (s.y[i] - cy);
  }
  std::vector<double> ys = s.y;
  const std::size_t k = s.size() / 32;
  std::nth_element(ys.begin(), ys.begin() + static_cast<std::ptrdiff_t>(k), ys.end());
  f.cx = cx / length_scale;
  f.cy = cy / length_scale;
  f.sxx = mxx / n / (length_scale * length_scale);
  f.syy = myy / n / (length_scale * length_scale);
  f.front = ys[k] / length_scale;
  return f;
}

const Sample* Trajectory::at(int base_cycle) const {
  for (const auto& s : samples)
    if (s.base_cycle == base_cycle) return &s;
  return nullptr;
}

double rms_gap(const Sample& a, const Sample& b) {
  double sum = 0;
  for (std::size_t i = 0; i < a.x.size(); ++i) sum += (a.x[i] - b.x[i]) * (a.x[i] - b.x[i]) + (a.y[i] - b.y[i]) * (a.y[i] - b.y[i]);
  return std::sqrt(sum / static_cast<double>(a.x.size()));
}

std::map<std::string, double> errors_against(const Trajectory& run, const Trajectory& ref, const std::vector<int>& at) {
  std::map<std::string, double> e;
  double worst_ratio = 0;
  bool all_ratios = true;
  for (int c : at) {
    const Sample* a = run.at(c);
    const Sample* b = ref.at(c);
    if (a == nullptr || b == nullptr) {
      all_ratios = false;
      continue;
    }
    const double r = std::fabs(a->f.ratio - b->f.ratio) / std::fabs(b->f.ratio);
    e[fmt::format("ratio_{}", c)] = r;
    worst_ratio = std::max(worst_ratio, r);
    e[fmt::format("centre_{}", c)] = std::max(std::fabs(a->f.cx - b->f.cx), std::fabs(a->f.cy - b->f.cy));
    e[fmt::format("moments_{}", c)] = std::fabs((a->f.sxx + a->f.syy) - (b->f.sxx + b->f.syy)) / (b->f.sxx + b->f.syy);
    e[fmt::format("front_{}", c)] = std::fabs(a->f.front - b->f.front);
    if (!a->x.empty() && a->x.size() == b->x.size()) e[fmt::format("positions_{}", c)] = rms_gap(*a, *b);
  }
  if (all_ratios && !at.empty()) e["ratio_max"] = worst_ratio;
  if (!at.empty()) {
    const Sample *a0 = run.at(0), *b0 = ref.at(0), *a = run.at(at.back()), *b = ref.at(at.back());
    if (a0 && b0 && a && b && std::isfinite(a->f.energy) && std::isfinite(b->f.energy))
      e["energy_drift"] = std::fabs((a->f.energy - a0->f.energy) - (b->f.energy - b0->f.energy)) / std::fabs(b0->f.energy);
  }
  if (!run.samples.empty() && !run.samples.front().x.empty()) {
    double diverged = run.samples.back().time;
    for (const auto& s : run.samples) {
      const Sample* b = ref.at(s.base_cycle);
      if (b == nullptr || b->x.size() != s.x.size()) continue;
      if (rms_gap(s, *b) > kDivergenceGap) {
        diverged = s.time;
        break;
      }
    }
    e["divergence"] = diverged;
  }
  return e;
}

std::map<std::string, double> values_at(const Trajectory& run, const std::vector<int>& at) {
  std::map<std::string, double> v;
  for (int c : at) {
    const Sample* a = run.at(c);
    if (a == nullptr) continue;
    v[fmt::format("ratio_{}", c)] = a->f.ratio;
    v[fmt::format("cx_{}", c)] = a->f.cx;
    v[fmt::format("cy_{}", c)] = a->f.cy;
    v[fmt::format("moments_{}", c)] = a->f.sxx + a->f.syy;
    v[fmt::format("front_{}", c)] = a->f.front;
    if (std::isfinite(a->f.energy)) v[fmt::format("energy_{}", c)] = a->f.energy;
  }
  return v;
}

}  // namespace maniac::accuracy
