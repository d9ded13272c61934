// Every value a run carries from one cycle to the next, by name. Each
// simulation lists its fields once (Simulation::fields) and the same list
// saves and restores it (sim/checkpoint.hpp); what a step recomputes before
// using it is not listed.
#pragma once

#include <cstdint>
#include <vector>

#include "sim/state.hpp"

namespace maniac::sim {

class StateFields {
 public:
  virtual ~StateFields() = default;
  virtual void field(const char* name, std::vector<double>& v) = 0;
  virtual void field(const char* name, std::vector<std::int32_t>& v) = 0;
  virtual void field(const char* name, std::vector<std::int64_t>& v) = 0;  // 40-bit words
  // Single values go as one-element lists.
  void value(const char* name, double& v) { one<double>(name, v); }
  void value(const char* name, int& v) { one<std::int32_t>(name, v); }
  void value(const char* name, std::int64_t& v) { one<std::int64_t>(name, v); }
  void points(State& s) {
    field("x", s.x);
    field("y", s.y);
    field("vx", s.vx);
    field("vy", s.vy);
    field("fx", s.fx);
    field("fy", s.fy);
  }

 private:
  template <typename List, typename T>
  void one(const char* name, T& v) {
    std::vector<List> list{static_cast<List>(v)};
    field(name, list);
    v = static_cast<T>(list.at(0));
  }
};

}  // namespace maniac::sim
