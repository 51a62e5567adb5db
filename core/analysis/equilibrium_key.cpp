#include "core/analysis/equilibrium_key.hpp"

#include <cstring>
#include <type_traits>

namespace railcar {

namespace {

/// Appends values as their bytes, each sequence with its length first, so that
/// no two different inputs give the same bytes.
struct KeyWriter {
  std::string out;

  void bytes(const void* p, size_t n) { out.append(static_cast<const char*>(p), n); }
  template <class T>
  void value(const T& v) {
    static_assert(std::is_arithmetic_v<T> || std::is_enum_v<T> || std::is_pointer_v<T>);
    bytes(&v, sizeof v);
  }
  void value(const std::string& s) {
    value(s.size());
    bytes(s.data(), s.size());
  }
  void value(const DofKind& k) {
    value(k.motion);
    value(k.axis);
    value(k.shape);
  }
  void value(const KernelStep& s) {
    value(s.kind);
    value(s.index);
  }
  void value(const KernelSum& s) {
    value(s.target), value(s.operand), value(s.values), value(s.op);
    value(s.rows), value(s.width), value(s.target_at), value(s.operand_at), value(s.value_at);
    value(s.consecutive);
  }
  void value(const KernelCopy& c) {
    value(c.target), value(c.operand);
    value(c.rows), value(c.target_at), value(c.operand_at);
  }
  template <class T>
  void value(const std::vector<T>& v) {
    value(v.size());
    if constexpr (std::is_arithmetic_v<T>)
      bytes(v.data(), v.size() * sizeof(T));
    else
      for (const auto& x : v) value(x);
  }
  void value(const std::vector<char>& v) {
    value(v.size());
    bytes(v.data(), v.size());
  }
  void value(const Eigen::MatrixXd& a) {
    value(a.rows()), value(a.cols());
    bytes(a.data(), static_cast<size_t>(a.size()) * sizeof(double));
  }
  void value(const Eigen::VectorXd& a) {
    value(a.size());
    bytes(a.data(), static_cast<size_t>(a.size()) * sizeof(double));
  }
  void value(const KernelProgram& p) {
    value(p.steps), value(p.sums), value(p.copies), value(p.target), value(p.operand), value(p.literal);
  }
};

/// Reads what KeyWriter wrote, in the same order; any read beyond the end
/// leaves `ok` false (and the values read after it zero).
struct KeyReader {
  const std::string& in;
  size_t at;
  bool ok = true;

  void bytes(void* p, size_t n) {
    if (n == 0) return;  // an empty sequence's data() may be null: memcpy and memset take no null pointer
    if (!ok || n > in.size() - at) {
      ok = false;
      std::memset(p, 0, n);
      return;
    }
    std::memcpy(p, in.data() + at, n);
    at += n;
  }
  template <class T>
  void value(T& v) {
    static_assert(std::is_arithmetic_v<T> || std::is_enum_v<T>);
    bytes(&v, sizeof v);
  }
  size_t length(size_t each) {  // a sequence's length, no longer than the bytes left could hold
    size_t n = 0;
    value(n);
    if (ok && n > (in.size() - at) / each) ok = false;
    return ok ? n : 0;
  }
  void value(std::string& s) {
    s.resize(length(1));
    bytes(s.data(), s.size());
  }
  template <class T>
  void value(std::vector<T>& v) {
    if constexpr (std::is_arithmetic_v<T>) {
      v.resize(length(sizeof(T)));
      bytes(v.data(), v.size() * sizeof(T));
    } else {
      v.resize(length(sizeof(size_t)));  // every element holds a length at least
      for (auto& x : v) value(x);
    }
  }
  void value(ConnectorRest& c) {
    value(c.name), value(c.type), value(c.group), value(c.role), value(c.row), value(c.row_index);
    value(c.deflection), value(c.force), value(c.clearance), value(c.gap_element), value(c.in_contact);
  }
  void value(HeldElement& h) {
    value(h.clearance_element), value(h.sliders), value(h.edge), value(h.friction_force), value(h.capacity);
  }
};

void write_connector(KeyWriter& k, const ConnectorRest& c) {
  k.value(c.name), k.value(c.type), k.value(c.group), k.value(c.role), k.value(c.row), k.value(c.row_index);
  k.value(c.deflection), k.value(c.force), k.value(c.clearance), k.value(c.gap_element), k.value(c.in_contact);
}

}  // namespace

std::string equilibrium_result_bytes(const EquilibriumResult& r) {
  KeyWriter k;
  k.value(r.found), k.value(r.status), k.value(r.q), k.value(r.slip), k.value(r.iterations);
  k.value(r.residual), k.value(r.total_weight);
  k.value(r.connectors.size());
  for (const ConnectorRest& c : r.connectors) write_connector(k, c);
  k.value(r.held.size());
  for (const HeldElement& h : r.held) {
    k.value(h.clearance_element), k.value(h.sliders), k.value(h.edge), k.value(h.friction_force), k.value(h.capacity);
  }
  k.value(r.friction_sliding);
  return std::move(k.out);
}

bool equilibrium_result_from_bytes(const std::string& bytes, size_t at, EquilibriumResult& r) {
  if (at > bytes.size()) return false;
  KeyReader k{bytes, at};
  k.value(r.found), k.value(r.status), k.value(r.q), k.value(r.slip), k.value(r.iterations);
  k.value(r.residual), k.value(r.total_weight);
  k.value(r.connectors), k.value(r.held), k.value(r.friction_sliding);
  return k.ok && k.at == bytes.size();
}

std::string equilibrium_key(const Model& m, const EquilibriumOptions& o) {
  KeyWriter k;
  k.value(m.numerics), k.value(m.nq), k.value(m.dof_names), k.value(m.dof_kinds);
  k.value(m.body_names), k.value(m.body_dof_start), k.value(m.body_dof_count);
  k.value(m.stiffness), k.value(m.damping), k.value(m.gravity_force), k.value(m.load_scale);
  k.value(m.ni), k.value(m.indep_full), k.value(m.dep_full), k.value(m.dep_start), k.value(m.dep_col), k.value(m.dep_coef);
  k.value(m.block_start), k.value(m.block_dof), k.value(m.block_inv_start), k.value(m.block_inv);
  k.value(m.lag_row), k.value(m.lag_col), k.value(m.lag_value);
  const CoordinateTable& c = m.coords;
  k.value(c.count), k.value(c.start), k.value(c.dof), k.value(c.coeff), k.value(c.rated);
  const KernelLayout& L = m.kernel;
  k.value(L.derivative), k.value(L.commit);
  k.value(L.gravity), k.value(L.body_coef), k.value(L.lag_coef), k.value(L.diag_inv), k.value(L.dense_inv), k.value(L.lag_cols);
  for (const ConnectorBatch& b : m.batches) {
    k.value(b.type), k.value(b.count), k.value(b.rows_per), k.value(b.stride);
    k.value(b.coord), k.value(b.rail), k.value(b.lateral_rail), k.value(b.params), k.value(b.law), k.value(b.memory), k.value(b.names);
  }
  const PluginConnectorBatch& pb = m.plugin_connectors;
  k.value(pb.count), k.value(pb.coord), k.value(pb.param_start), k.value(pb.memory_start), k.value(pb.params);
  for (auto* f : pb.force) k.value(f);  // the law itself: its code, by address within this process
  for (auto* f : pb.tangent) k.value(f);
  for (auto* f : pb.clearance) k.value(f);
  k.value(pb.label), k.value(pb.names);
  k.value(m.slider_count), k.value(m.integrated_slip), k.value(m.rail_channels), k.value(m.lateral_rail);
  k.value(m.axle_x);
  k.value(static_cast<const void*>(m.track_geometry.get()));  // a car with one bypasses the cache (static_equilibrium.cpp)
  for (const BodyPoint& p : m.points) {
    k.value(p.body), k.value(p.name);
    for (int i = 0; i < 3; ++i) k.value(p.position[i]);
    k.value(p.carbody), k.value(p.vertical_dof), k.value(p.lateral_dof), k.value(p.vertical_coeff),
        k.value(p.lateral_coeff);
  }
  k.value(m.points.size());
  k.value(m.mass), k.value(m.T), k.value(m.reduced_mass), k.value(m.q0), k.value(m.slip0);
  k.value(m.body_x), k.value(m.gravity), k.value(m.curvature), k.value(m.cant_angle), k.value(m.level_gravity);

  k.value(o.max_iterations), k.value(o.tolerance), k.value(o.fd_step), k.value(o.friction_may_hold);
  k.value(o.pin_inside), k.value(o.rail_z), k.value(o.start), k.value(o.from_nearby_state), k.value(o.max_step),
      k.value(o.stuck_memory);
  return std::move(k.out);
}

}  // namespace railcar
