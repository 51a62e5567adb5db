#include "core/kernel/kernel_codegen.hpp"

#include <cmath>
#include <cstdio>
#include <functional>
#include <map>
#include <set>
#include <sstream>
#include <stdexcept>
#include <utility>
#include <vector>

#include "components/connectors/connector_types.hpp"
#include "core/util/exact_number.hpp"

// The generated code is the Model's kernel programs (KernelLayout::derivative
// and commit, core/assembler/kernel_program.hpp) written out, the very
// programs the generic kernel (core/kernel/force_kernel.cpp) interprets, and
// calls the same law functions (components/connectors/*.hpp, compiled into the
// unit) on the same inputs. Where the generic kernel starts a
// sum at -0.0 (gather_any, scatter_any, the dense mass solve, the dependent
// DOFs, the per-coordinate force sums), the generated one starts at the first
// term: -0.0 + a is a for every a, so the bits are the same and no add is
// spent (a start at +0.0 would need one, as 0.0 + -0.0 is +0.0).

namespace railcar {

namespace {

#define RAILCAR_STRINGIFY_(...) #__VA_ARGS__
#define RAILCAR_STRINGIFY(...) RAILCAR_STRINGIFY_(__VA_ARGS__)

/// A double literal that reads back as exactly `v` (exact_number's %.17g round-trips; the
/// compiler converts decimal literals correctly rounded).
std::string lit(double v) {
  if (std::isnan(v)) return "__builtin_nan(\"\")";
  if (std::isinf(v)) return v > 0 ? "__builtin_inf()" : "(-__builtin_inf())";
  std::string s = exact_number(v);
  if (s.find_first_of(".e") == std::string::npos) s += ".0";
  if (s[0] == '-') s = "(" + s + ")";
  return s;
}

/// A connector name safe inside a // comment.
std::string comment(const std::string& name) {
  std::string s = name;
  for (char& ch : s)
    if (!((ch >= 'a' && ch <= 'z') || (ch >= 'A' && ch <= 'Z') || (ch >= '0' && ch <= '9') || ch == '_' || ch == '-' ||
          ch == '.'))
      ch = '?';
  return s;
}

std::string idx(const char* prefix, int i) {
  std::string s = prefix;  // (not prefix + std::to_string(i): a false -Wrestrict in GCC 12)
  s += std::to_string(i);
  return s;
}

/// One statement (or block) of the generated derivative, with the names it
/// reads and writes: locals ("x3", "f3", "Qi7") and array elements
/// ("slip[0]", "qdd_prev[4]"). `producer`: a definition with no inputs but y
/// (a coordinate, a zero force sum), emitted only where first needed.
struct Unit {
  std::string text;
  std::vector<std::string> reads, writes;
  bool producer = false;
  bool tail = false;  // after the connectors: the Qi sums, the mass solve, the stores
};

/// The units in an order of their dependencies (read after write, write after
/// read or write, on every name) that keeps values short-lived: the connectors
/// in their order, each preceded by the producers it needs, and each tail
/// statement as soon as its inputs are complete. GCC does not schedule before
/// register allocation on x86, so the source order is the live ranges; any
/// such order computes every value from the same operands by the same
/// operations, so the bits are those of the generic kernel's order.
std::string schedule(const std::vector<Unit>& units) {
  const size_t n = units.size();
  std::vector<std::set<size_t>> deps(n), succ(n);
  std::map<std::string, size_t> last_write;
  std::map<std::string, std::vector<size_t>> readers;  // since the last write
  for (size_t k = 0; k < n; ++k) {
    for (const std::string& r : units[k].reads)
      if (auto w = last_write.find(r); w != last_write.end()) deps[k].insert(w->second);
    for (const std::string& w : units[k].writes) {
      if (auto lw = last_write.find(w); lw != last_write.end()) deps[k].insert(lw->second);
      for (size_t r : readers[w]) deps[k].insert(r);
    }
    for (const std::string& r : units[k].reads) readers[r].push_back(k);
    for (const std::string& w : units[k].writes) {
      last_write[w] = k;
      readers[w].clear();
    }
    deps[k].erase(k);
    for (size_t d : deps[k]) succ[d].insert(k);
  }
  std::vector<char> done(n, 0);
  std::string out;
  std::function<void(size_t)> emit = [&](size_t k) {
    if (done[k]) return;
    for (size_t d : deps[k]) emit(d);
    done[k] = 1;
    out += units[k].text;
    for (size_t s : succ[k]) {
      if (done[s] || !units[s].tail) continue;
      bool ready = true;
      for (size_t d : deps[s]) ready = ready && done[d];
      if (ready) emit(s);
    }
  };
  for (size_t k = 0; k < n; ++k)
    if (!units[k].producer && !units[k].tail) emit(k);
  for (size_t k = 0; k < n; ++k) emit(k);
  return out;
}

class Generator {
 public:
  /// lanes: 0, the scalar kernel; W > 0, the lane kernel of W cases (kernel_codegen.hpp);
  /// shared: a lane kernel reading one pack for every lane (LaneConstants::shared).
  Generator(const Model& m, int lanes, bool shared = false)
      : m_(m),
        k_(kernel_constants(m)),
        force_start_(ConnectorForces::starts(force_rows(m))),
        lanes_(lanes),
        shared_(lanes > 0 && shared) {}

  std::string run() {
    const Model& m = m_;
    o_ << "// Generated by railcar (core/kernel/kernel_codegen.cpp): the force kernel of one\n"
       << "// assembled model, straight-line" << (lanes_ ? ", " + std::to_string(lanes_) + " cases a call" : "")
       << (shared_ ? ", one constant pack for every lane" : "")
       << ". Do not edit; see docs/model.md.\n"
       << "// nq = " << m.nq << ", ni = " << m.ni << ", coordinates = " << m.coords.count
       << ", constants = " << k_.size << ", numerics = " << (m.numerics == Numerics::listing ? "listing" : "exact")
       << "\n"
       << "#define RAILCAR_GENERATED_KERNEL 1\n"
       << "#include \"components/connectors/connector_list.hpp\"\n"
       << RAILCAR_STRINGIFY(RAILCAR_GENERATED_DATA_STRUCT) << "\n"
       << "#define RAILCAR_EXPORT extern \"C\" __attribute__((visibility(\"default\")))\n"
       << "RAILCAR_EXPORT int railcar_generated_abi() { return " << kGeneratedKernelAbi << "; }\n\n";
    if (lanes_) lane_preamble();
    derivative();
    commit();
    return o_.str();
  }

 private:
  const Model& m_;
  const KernelConstants k_;
  const ConnectorForces::Starts force_start_;  // Data::force's layout
  /// A wheel-load reader's sources (ConnectorBatch::loads: type and row of
  /// each wheel's contact): their slots in `out`, left and right, which the
  /// unit reads (the contacts' units write them earlier in the step).
  std::pair<int, int> wheel_load_slots(const int* lf, Unit& u) const {
    const int left = force_start_[lf[0]] + lf[1], right = force_start_[lf[2]] + lf[3];
    u.reads.push_back("out[" + std::to_string(left) + "]");
    u.reads.push_back("out[" + std::to_string(right) + "]");
    return {left, right};
  }
  std::ostringstream o_;
  /// The local holding each full DOF's acceleration so far (the last write wins, as in the generic kernel).
  std::map<int, std::string> qdd_;
  int dependent_ = 0;  // constrained-DOF accelerations named so far
  const int lanes_;    // 0: scalar; else the lanes W
  const bool shared_;  // a lane kernel whose lanes read one constant pack

  /// The lane kernel's value type, helpers and data (kernel_binding.hpp's
  /// RAILCAR_LANE_DATA_STRUCT): a value of every lane in one GCC vector, whose
  /// + - * are each lane's IEEE operation (no contraction: -ffp-contract=off).
  /// Arrays are [index][lane]; L(a, i) loads element i of every lane, S stores it.
  void lane_preamble() {
    const int W = lanes_;
    std::string all;
    for (int l = 0; l < W; ++l) all += l ? ", s" : "s";
    o_ << RAILCAR_STRINGIFY(RAILCAR_LANE_DATA_STRUCT) << "\n"
       << "RAILCAR_EXPORT int railcar_generated_lane_abi() { return " << kLaneKernelAbi << "; }\n"
       << "RAILCAR_EXPORT int railcar_generated_lanes() { return " << W << "; }\n"
       << "enum { W = " << W << " };\n"
       << "typedef double V __attribute__((vector_size(" << 8 * W << ")));\n"
       << "static inline V L(const double* a, int i) { V v; __builtin_memcpy(&v, a + i * W, sizeof v); return v; }\n"
       << "static inline void S(double* a, int i, V v) { __builtin_memcpy(a + i * W, &v, sizeof v); }\n"
       << "static inline V splat(double s) { return (V){" << all << "}; }\n\n";
  }
  /// The scalar type of a local: one case's double, or every lane's V.
  const char* real() const { return lanes_ ? "V" : "double"; }
  /// Element i of array a as a value: a[i], or every lane's L(a, i).
  std::string load(const std::string& a, int i) const {
    return lanes_ ? "L(" + a + ", " + std::to_string(i) + ")" : a + "[" + std::to_string(i) + "]";
  }
  /// Element i of array a, lane l of it in a lane kernel (inside a per-lane loop).
  std::string lane_element(const std::string& a, int i) const {
    return lanes_ ? a + "[" + std::to_string(i) + " * W + l]" : a + "[" + std::to_string(i) + "]";
  }
  /// A local's value in a per-lane loop: name[l] (a lane of a vector), or the scalar itself.
  std::string lane_of(const std::string& local) const { return lanes_ ? local + "[l]" : local; }

  std::string x(int c) const { return idx("x", c); }
  /// The rate the generic kernel reads: coord_v, written for rated coordinates only (else its initial 0).
  std::string v(int c) const { return m_.coords.rated[c] ? idx("v", c) : "0.0"; }
  std::string f(int c) const { return idx("f", c); }
  /// Element i of the packed constants from `base` (KernelConstants).
  std::string K(int base, size_t i) const { return constant(base + static_cast<int>(i)); }
  /// Constant i of the pack as a value: K[i]; in a lane kernel every lane's
  /// from the interleaved packs (L), or, with one pack for every lane, K[i] in
  /// every lane (splat: the same double, so each lane's operation is the same).
  std::string constant(int i) const {
    return shared_ ? "splat(K[" + std::to_string(i) + "])" : load("K", i);
  }

  static int type(ConnectorType t) { return static_cast<int>(t); }

  /// Connector i of batch b, as force_kernel.cpp's evaluate_batch: the law's
  /// inputs, its call, the memory, the stored forces and (accumulate) the sums.
  /// memory_target: where a numerics memory goes (slip or slip_trial). Empty
  /// text if there is nothing to do (commit: no memory to update).
  Unit instance(const ConnectorBatch& b, int i, const char* memory_target, bool accumulate) const {
    const ConnectorTypeInfo& info = connector_info(b.type);
    const int R = info.rows, t = type(b.type), mode = b.law[i];
    const bool with_memory = info.memory_slots > 0;
    const bool integrated = with_memory && info.integrated(mode);
    Unit u;
    if (!accumulate && (!with_memory || integrated)) return u;
    if (lanes_ && info.lane_ready) return lane_instance(b, i, memory_target, accumulate);
    std::string xs, vs;
    for (int r = 0; r < R; ++r) {
      const int c = b.coord[i * R + r];
      std::string xr = info.reads_position || info.uses_rail ? lane_of(x(c)) : "0.0";
      std::string vr = info.reads_rate ? (m_.coords.rated[c] ? lane_of(v(c)) : v(c)) : "0.0";
      if (info.reads_position || info.uses_rail) u.reads.push_back(x(c));
      if (info.reads_rate && m_.coords.rated[c]) u.reads.push_back(v(c));
      if (info.uses_rail && r == 0) {
        if (b.rail[i] < 0 || b.rail[i] >= m_.rail_channels) throw std::logic_error("a rail law without a rail channel");
        xr = lane_element("rail_z", b.rail[i]) + " + " + lane_of(x(c));
        vr = lane_element("rail_zd", b.rail[i]) + " + " + (m_.coords.rated[c] ? lane_of(v(c)) : v(c));
        u.reads.push_back(x(c));
        if (m_.coords.rated[c]) u.reads.push_back(v(c));
      }
      xs += (r ? ", " : "") + xr;
      vs += (r ? ", " : "") + vr;
    }
    const std::string mem = with_memory ? "slip[" + std::to_string(b.memory[i]) + "]" : "0.0";
    if (with_memory) u.reads.push_back(mem);
    const std::string mem_in = with_memory ? lane_element("slip", b.memory[i]) : "0.0";
    // A lane kernel calls the law once per lane, on that lane's inputs and
    // parameters (its own pack, Kl[l]): the scalar call's bits in every lane.
    const std::string params = lanes_ ? "Kl[l] + " : "K + ";
    const char* in_loop = lanes_ ? "  " : "";
    std::ostringstream o;
    o << "  {  // " << comment(b.names[i]) << "\n";
    if (lanes_) {
      if (accumulate) o << "    double fo[" << R << "][W];\n";
      o << "    _Pragma(\"GCC unroll 8\") for (int l = 0; l < W; ++l) {\n";
    }
    // A lateral law on an axle reads its rails' lateral channels (LawInput::rail_y, rail_yd).
    std::string lateral;
    if (info.uses_lateral_rail && b.lateral_rail[i] >= 0 && m_.lateral_rail) {
      const int a = b.lateral_rail[i];
      lateral = ", {" + lane_element("rail_y", a) + ", " + lane_element("rail_y", a + 1) + "}, {" +
                lane_element("rail_yd", a) + ", " + lane_element("rail_yd", a + 1) + "}";
    }
    // A law that reads its wheels' loads: their contacts' stored forces, written earlier in the step.
    if (const int* lf = b.loads(i)) {
      if (lateral.empty()) lateral = ", {0.0, 0.0}, {0.0, 0.0}";
      const auto [left, right] = wheel_load_slots(lf, u);
      lateral += ", {" + lane_element("out", left) + ", " + lane_element("out", right) + "}";
    }
    o << in_loop << "    const railcar::LawInput<" << R << "> in{{" << xs << "}, {" << vs << "}, " << mem_in << lateral
      << "};\n"
      << in_loop << "    const railcar::LawOutput<" << R << "> o = " << info.law << "::evaluate(" << params
      << k_.params[t] + i * b.stride << ", " << mode << ", in);\n";
    if (integrated) {
      o << in_loop << "    " << lane_element("slip_rate", b.memory[i]) << " = o.memory_rate;\n";
      u.writes.push_back("slip_rate[" + std::to_string(b.memory[i]) + "]");
    } else if (with_memory) {
      o << in_loop << "    " << lane_element(memory_target, b.memory[i]) << " = o.memory;\n";
      u.writes.push_back(std::string(memory_target) + "[" + std::to_string(b.memory[i]) + "]");
    }
    for (int r = 0; r < R; ++r) {
      o << in_loop << "    " << lane_element("out", static_cast<int>(force_start_[t]) + i * R + r) << " = o.f[" << r
        << "];\n";
      u.writes.push_back("out[" + std::to_string(static_cast<int>(force_start_[t]) + i * R + r) + "]");
      if (accumulate && lanes_) o << "      fo[" << r << "][l] = o.f[" << r << "];\n";
    }
    if (lanes_) o << "    }\n";
    for (int r = 0; r < R && accumulate; ++r) {
      const std::string fc = f(b.coord[i * R + r]);
      if (lanes_) o << "    " << fc << " += L(fo[" << r << "], 0);\n";
      else o << "    " << fc << " += o.f[" << r << "];\n";
      u.reads.push_back(fc);
      u.writes.push_back(fc);
    }
    o << "  }\n";
    u.text = o.str();
    return u;
  }

  /// Connector i of batch b in a lane kernel, for a lane-ready law
  /// (connector_law.hpp): one call on vectors of every lane's inputs,
  /// parameters (the interleaved pack) and memory, the law's selects giving
  /// each lane the branch the scalar law takes for it.
  Unit lane_instance(const ConnectorBatch& b, int i, const char* memory_target, bool accumulate) const {
    const ConnectorTypeInfo& info = connector_info(b.type);
    const int R = info.rows, t = type(b.type), mode = b.law[i];
    const bool with_memory = info.memory_slots > 0;
    const bool integrated = with_memory && info.integrated(mode);
    Unit u;
    std::string xs, vs;
    for (int r = 0; r < R; ++r) {
      const int c = b.coord[i * R + r];
      const bool rated = m_.coords.rated[c];
      std::string xr = info.reads_position || info.uses_rail ? x(c) : "V{}";
      std::string vr = info.reads_rate && rated ? v(c) : "V{}";
      if (info.reads_position || info.uses_rail) u.reads.push_back(x(c));
      if (info.reads_rate && rated) u.reads.push_back(v(c));
      if (info.uses_rail && r == 0) {
        if (b.rail[i] < 0 || b.rail[i] >= m_.rail_channels) throw std::logic_error("a rail law without a rail channel");
        xr = load("rail_z", b.rail[i]) + " + " + x(c);
        vr = load("rail_zd", b.rail[i]) + " + " + (rated ? v(c) : "V{}");
        u.reads.push_back(x(c));
        if (rated) u.reads.push_back(v(c));
      }
      xs += (r ? ", " : "") + xr;
      vs += (r ? ", " : "") + vr;
    }
    if (with_memory) u.reads.push_back("slip[" + std::to_string(b.memory[i]) + "]");
    // Its wheels' loads (connector_law.hpp), every lane's from the contacts' stored forces.
    std::string loads;
    if (const int* lf = b.loads(i)) {
      const auto [left, right] = wheel_load_slots(lf, u);
      loads = ", {V{}, V{}}, {V{}, V{}}, {" + load("out", left) + ", " + load("out", right) + "}";
    }
    std::ostringstream o;
    o << "  {  // " << comment(b.names[i]) << " (lanes)\n    const V pk[] = {";
    const int at = k_.params[t] + i * b.stride;
    for (int j = 0; j < b.stride; ++j) o << (j ? ", " : "") << constant(at + j);
    o << "};\n"
      << "    const railcar::LawInput<" << R << ", V> in{{" << xs << "}, {" << vs << "}, "
      << (with_memory ? load("slip", b.memory[i]) : "V{}") << loads << "};\n"
      << "    const railcar::LawOutput<" << R << ", V> o = " << info.law << "::evaluate(pk, " << mode << ", in);\n";
    if (integrated) {
      o << "    S(slip_rate, " << b.memory[i] << ", o.memory_rate);\n";
      u.writes.push_back("slip_rate[" + std::to_string(b.memory[i]) + "]");
    } else if (with_memory) {
      o << "    S(" << memory_target << ", " << b.memory[i] << ", o.memory);\n";
      u.writes.push_back(std::string(memory_target) + "[" + std::to_string(b.memory[i]) + "]");
    }
    for (int r = 0; r < R; ++r) {
      o << "    S(out, " << static_cast<int>(force_start_[t]) + i * R + r << ", o.f[" << r << "]);\n";
      u.writes.push_back("out[" + std::to_string(static_cast<int>(force_start_[t]) + i * R + r) + "]");
    }
    for (int r = 0; r < R && accumulate; ++r) {
      const std::string fc = f(b.coord[i * R + r]);
      o << "    " << fc << " += o.f[" << r << "];\n";
      u.reads.push_back(fc);
      u.writes.push_back(fc);
    }
    o << "  }\n";
    u.text = o.str();
    return u;
  }

  /// The pointers a function body starts with: the packed constants and the force rows.
  void pointers() {
    o_ << "  const double* __restrict const K = d->constants;\n"
       << "  double* __restrict const out = d->force;\n"
       << "  (void)out;\n";
    if (lanes_) o_ << "  const double* const* __restrict const Kl = d->lane_constants;\n  (void)Kl;\n";
  }

  /// Where each KernelValues array sits in the packed constants.
  int base(KernelValues v) const {
    switch (v) {
      case KernelValues::gravity: return k_.gravity;
      case KernelValues::body_coef: return k_.body_coef;
      case KernelValues::lag_coef: return k_.lag_coef;
      case KernelValues::diag_inv: return k_.diag_inv;
      case KernelValues::dense_inv: return k_.dense_inv;
      case KernelValues::literal: break;
    }
    throw std::logic_error("literal coefficients have no place in the constants");
  }

  /// Element i of a space as the generated code reads it: y and the arrays as
  /// elements, the rest as locals.
  std::string element(KernelSpace s, int i) const {
    switch (s) {
      case KernelSpace::state: return load("y", i);
      case KernelSpace::coordinate: return x(i);
      case KernelSpace::coordinate_rate: return idx("v", i);
      case KernelSpace::coordinate_force: return f(i);
      case KernelSpace::generalised_force: return idx("Qi", i);
      case KernelSpace::reduced_acceleration: return idx("qi", i);
      case KernelSpace::acceleration: return qdd_.at(i);
      case KernelSpace::lagged_acceleration: return load("qdd_prev", i);
      case KernelSpace::one: break;
    }
    throw std::logic_error("a kernel statement reads no element");
  }

  /// Row r of sum s of program p, as one statement (kernel_program.hpp's form):
  /// its terms from the first product, left to right, the geometry as
  /// literals and the values from the packed constants.
  Unit sum_row(const KernelProgram& p, const KernelSum& s, int r) {
    const int t = p.target[s.target_at + r];
    const int* operand = p.operand.data() + s.operand_at + r * s.width;
    Unit u;
    std::string e;
    for (int k = 0; k < s.width; ++k) {
      const int at = s.value_at + r * s.width + k;
      std::string term = s.values == KernelValues::literal ? lit(p.literal[at]) : K(base(s.values), at);
      if (s.operand != KernelSpace::one) {
        const std::string a = element(s.operand, operand[k]);
        term += " * " + a;
        if (s.operand != KernelSpace::state) u.reads.push_back(a);
      }
      e += (k ? " + " : "") + term;
    }
    if (e.empty()) e = "-0.0";  // the sum of no terms
    // Literal terms only: one value for every lane.
    if (lanes_ && (s.operand == KernelSpace::one && s.values == KernelValues::literal)) e = "splat(" + e + ")";
    std::string name;
    if (s.target == KernelSpace::acceleration) name = idx("qd", dependent_++);
    else name = element(s.target, t);
    if (s.op != KernelSum::Op::assign) {
      u.reads.insert(u.reads.begin(), name);
      u.text = "  " + name + (s.op == KernelSum::Op::add ? " += " : " -= ") + e + ";\n";
    } else {
      // The force sums are added to later; every other value is written once.
      const bool sum = s.target == KernelSpace::coordinate_force || s.target == KernelSpace::generalised_force;
      u.text = std::string(sum ? "  " : "  const ") + real() + " " + name + " = " + e + ";\n";
    }
    u.writes.push_back(name);
    if (s.target == KernelSpace::reduced_acceleration) qdd_[m_.indep_full[t]] = name;
    if (s.target == KernelSpace::acceleration) qdd_[t] = name;
    return u;
  }

  /// The units of the connectors step (force_kernel.cpp's evaluate_connectors).
  void connectors(std::vector<Unit>& u, const char* memory_target, bool accumulate) const {
    for (const ConnectorBatch& b : m_.batches)
      for (int i = 0; i < b.count; ++i) {
        Unit c = instance(b, i, memory_target, accumulate);
        if (!c.text.empty()) u.push_back(std::move(c));
      }
  }

  /// The plugin laws, once per instance through their pointers.
  void plugin_connectors(std::vector<Unit>& u) const {
    const PluginConnectorBatch& pb = m_.plugin_connectors;
    for (int i = 0; i < pb.count; ++i) {
      const int c = pb.coord[i];
      std::ostringstream o;
      if (lanes_) plugin_lanes(o, i);
      else
        o << "  {  // " << comment(pb.names[i]) << " (plugin law)\n"
        << "    double F;\n"
        << "    try {\n"
        << "      F = d->plugin_law[" << i << "](d->plugin_params + " << pb.param_start[i] << ", " << x(c) << ", "
        << v(c) << ", d->plugin_memory + " << pb.memory_start[i] << ");\n"
        << "    } catch (...) {\n"
        << "      d->plugin_failed = " << i << ";\n"
        << "      throw;\n"
        << "    }\n"
        << "    d->plugin_force[" << i << "] = F;\n"
        << "    " << f(c) << " += F;\n"
        << "  }\n";
      // "plugin": plugin laws keep their relative order (a law may keep state of its own).
      std::vector<std::string> reads{x(c), f(c), "plugin"};
      if (m_.coords.rated[c]) reads.push_back(v(c));
      u.push_back({o.str(), reads, {f(c), "plugin"}, false, false});
    }
  }

  /// Plugin connector i in a lane kernel: once per lane that is evaluated
  /// (RailcarLaneData::active), on its own parameters and memory; a law that
  /// throws is reported for its lane (plugin_caught, called in the handler)
  /// and the other lanes go on.
  void plugin_lanes(std::ostringstream& o, int i) const {
    const PluginConnectorBatch& pb = m_.plugin_connectors;
    const int c = pb.coord[i];
    o << "  {  // " << comment(pb.names[i]) << " (plugin law)\n"
      << "    double F[W];\n"
      << "    for (int l = 0; l < W; ++l) {\n"
      << "      F[l] = 0.0;\n"
      << "      if (!(d->active >> l & 1u)) continue;\n"
      << "      try {\n"
      << "        F[l] = d->plugin_law[" << i << "](d->plugin_params[l] + " << pb.param_start[i] << ", "
      << lane_of(x(c)) << ", " << (m_.coords.rated[c] ? lane_of(v(c)) : v(c)) << ", d->plugin_memory[l] + "
      << pb.memory_start[i] << ");\n"
      << "      } catch (...) {\n"
      << "        d->plugin_caught(d->host, l, " << i << ");\n"
      << "      }\n"
      << "      d->plugin_force[" << i << " * W + l] = F[l];\n"
      << "    }\n"
      << "    " << f(c) << " += L(F, 0);\n"
      << "  }\n";
  }

  /// The stores of every full DOF's acceleration into ydot, once the program
  /// has computed them all (the generic kernel stores each as it computes it).
  void store_accelerations(std::vector<Unit>& u) const {
    if (static_cast<int>(qdd_.size()) != m_.nq) throw std::logic_error("a DOF's acceleration is never written");
    for (const auto& [k, name] : qdd_)
      u.push_back({lanes_ ? "  S(ydot, " + std::to_string(m_.nq + k) + ", " + name + ");\n"
                          : "  ydot[" + std::to_string(m_.nq + k) + "] = " + name + ";\n",
                   {name}, {}, false, true});
  }

  /// Program p as units: the statements before the connectors are producers
  /// (emitted where first needed, and not at all if nothing reads them; the
  /// rates' copy excepted), those after them the tail. `memory_target`,
  /// `accumulate`: what the connectors step does (derivative: the numerics'
  /// rule and the force sums; commit: slip, no sums).
  std::vector<Unit> units(const KernelProgram& p, const char* memory_target, bool accumulate) {
    const int nq = m_.nq;
    std::vector<Unit> u;
    bool tail = false, stored = false;
    for (const KernelStep& step : p.steps) {
      switch (step.kind) {
        case KernelStep::Kind::rates:
          // As the generic kernel's memcpy (a copy: the same bits, in a few vector moves).
          u.push_back({"  __builtin_memcpy(ydot, y + " + std::to_string(nq) + (lanes_ ? " * W" : "") + ", " +
                           std::to_string(nq) + (lanes_ ? " * W" : "") + " * sizeof(double));\n",
                       {}, {}, false, false});
          break;
        case KernelStep::Kind::sum: {
          const KernelSum& s = p.sums[step.index];
          for (int r = 0; r < s.rows; ++r) {
            Unit row = sum_row(p, s, r);
            row.producer = !tail;
            row.tail = tail;
            u.push_back(std::move(row));
          }
          break;
        }
        case KernelStep::Kind::connectors:
          connectors(u, memory_target, accumulate);
          tail = true;
          break;
        case KernelStep::Kind::plugin_connectors:
          plugin_connectors(u);
          tail = true;
          break;
        case KernelStep::Kind::copy: {
          if (!stored) store_accelerations(u);
          stored = true;
          const KernelCopy& c = p.copies[step.index];
          for (int r = 0; r < c.rows; ++r) {
            const std::string to = element(c.target, p.target[c.target_at + r]);
            const std::string from = element(c.operand, p.operand[c.operand_at + r]);
            // A lane kernel's only copy is into an array (the lag): a store.
            if (lanes_ && c.target != KernelSpace::lagged_acceleration)
              throw std::logic_error("a lane kernel copies into the lagged accelerations only");
            const std::string text = lanes_ ? "  S(qdd_prev, " + std::to_string(p.target[c.target_at + r]) + ", " + from + ");\n"
                                            : "  " + to + " = " + from + ";\n";
            u.push_back({text, {from}, {to}, false, true});
          }
          break;
        }
      }
    }
    if (!stored && !qdd_.empty()) store_accelerations(u);
    // Producers that nothing reads (a coordinate only a rate-reading law uses) are not written.
    std::set<std::string> read;
    for (const Unit& x : u) read.insert(x.reads.begin(), x.reads.end());
    std::vector<Unit> kept;
    for (Unit& x : u) {
      bool used = !x.producer;
      for (const std::string& w : x.writes) used = used || read.count(w) > 0;
      if (used) kept.push_back(std::move(x));
    }
    return kept;
  }

  void derivative() {
    const Model& m = m_;
    const char* prefix = lanes_ ? "railcar_generated_lane_" : "railcar_generated_";
    const char* data = lanes_ ? "RailcarLaneData" : "RailcarGeneratedData";
    o_ << "RAILCAR_EXPORT void " << prefix << "derivative(const double* __restrict y, double* __restrict ydot,\n"
       << "                                                " << data << "* __restrict d) {\n"
       << "  double* __restrict const slip = d->slip;\n"
       << "  double* __restrict const slip_trial = d->slip_trial;\n"
       << "  double* __restrict const slip_rate = d->slip_rate;\n"
       << "  double* __restrict const qdd_prev = d->qdd_prev;\n"
       << "  const double* __restrict const rail_z = d->rail_z;\n"
       << "  const double* __restrict const rail_zd = d->rail_zd;\n"
       << "  (void)slip; (void)slip_trial; (void)slip_rate; (void)qdd_prev; (void)rail_z; (void)rail_zd;\n";
    if (m.lateral_rail)  // only a car with lateral laws on its axles reads them
      o_ << "  const double* __restrict const rail_y = d->rail_y;\n"
         << "  const double* __restrict const rail_yd = d->rail_yd;\n";
    pointers();
    qdd_.clear();
    dependent_ = 0;
    o_ << schedule(units(m.kernel.derivative, m.numerics == Numerics::listing ? "slip" : "slip_trial", true))
       << "}\n\n";
  }

  /// commit_step's program: the committing laws' coordinates and the laws
  /// (exact numerics; for listing numerics, or no memory to commit, the
  /// program is empty and commit_step returns at once).
  void commit() {
    const KernelProgram& p = m_.kernel.commit;
    o_ << "RAILCAR_EXPORT void " << (lanes_ ? "railcar_generated_lane_commit" : "railcar_generated_commit")
       << "(const double* __restrict y, " << (lanes_ ? "RailcarLaneData" : "RailcarGeneratedData") << "* __restrict d) {\n";
    if (p.steps.empty()) {
      o_ << "  (void)y;\n  (void)d;\n}\n";
      return;
    }
    o_ << "  double* __restrict const slip = d->slip;\n";
    pointers();
    qdd_.clear();
    // In program order: the producers have no dependencies but y.
    for (const Unit& c : units(p, "slip", false)) o_ << c.text;
    o_ << "}\n";
  }
};

}  // namespace

KernelConstants kernel_constants(const Model& m) {
  KernelConstants k;
  int at = 0;
  for (int t = 0; t < kConnectorTypeCount; ++t) {
    k.params[t] = at;
    at += static_cast<int>(m.batches[t].params.size());
  }
  const KernelLayout& L = m.kernel;
  k.gravity = at;
  k.body_coef = k.gravity + static_cast<int>(L.gravity.size());
  k.lag_coef = k.body_coef + static_cast<int>(L.body_coef.size());
  k.diag_inv = k.lag_coef + static_cast<int>(L.lag_coef.size());
  k.dense_inv = k.diag_inv + static_cast<int>(L.diag_inv.size());
  k.size = k.dense_inv + static_cast<int>(L.dense_inv.size());
  return k;
}

std::vector<double> pack_kernel_constants(const Model& m) {
  std::vector<double> pack;
  pack.reserve(static_cast<size_t>(kernel_constants(m).size));
  for (const ConnectorBatch& b : m.batches) pack.insert(pack.end(), b.params.begin(), b.params.end());
  const KernelLayout& L = m.kernel;
  for (const std::vector<double>* a : {&L.gravity, &L.body_coef, &L.lag_coef, &L.diag_inv, &L.dense_inv})
    pack.insert(pack.end(), a->begin(), a->end());
  return pack;
}

std::string generate_kernel_source(const Model& m) { return Generator(m, 0).run(); }

std::string generate_lane_kernel_source(const Model& m, int lanes, LaneConstants constants) {
  if (lanes < 2) throw std::logic_error("a lane kernel has 2 or more lanes");
  return Generator(m, lanes, constants == LaneConstants::shared).run();
}

}  // namespace railcar
