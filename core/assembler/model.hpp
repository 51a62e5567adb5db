// The compiled assembly (MuJoCo's mjModel in spirit): immutable flat arrays
// with counts and offsets, read by the force kernel. Mutable numbers (slider
// memories, lagged accelerations, rail inputs, scratch) live in Data.
//
// State layout: y = [q (nq positions), qd (nq velocities)], DOF k named
// dof_names[k] ("carbody.roll", "bolster_lead.vertical").
#pragma once

#include <Eigen/Dense>
#include <array>
#include <memory>
#include <string>
#include <vector>

#include "components/registry.hpp"
#include "core/assembler/connector_forces.hpp"
#include "core/assembler/kernel_binding.hpp"
#include "core/assembler/kernel_program.hpp"

namespace railcar {

enum class Numerics { exact, listing };

struct CompiledKernel;  // core/kernel/compiled_kernel.hpp
class TrackGeometry;    // core/rail/track_geometry.hpp

/// The relative coordinates the connectors measure, shared: coordinate c is
///   d_c = sum_{k in [start[c], start[c+1])} coeff[k] * q[dof[k]]
/// (+ a rail input for wheel/rail contacts). Connectors across the same two
/// points share one coordinate, as the listing computes DBSR1V once for the
/// spring, clearance spring, Stucki damper and friction of a suspension group;
/// the kernel evaluates each coordinate (and its rate where a connector needs
/// it) once, sums the connectors' forces per coordinate and scatters each sum
/// once: Q[dof[k]] -= coeff[k] * F_c (F acts +F on body a, -F on body b).
struct CoordinateTable {
  int count = 0;
  std::vector<int> start{0};
  std::vector<int> dof;
  std::vector<double> coeff;
  std::vector<char> rated;  // per coordinate: some connector reads its rate

  /// d_c at the full positions q (no rail input), outside the kernel's loops.
  double value(int c, const double* q) const {
    double s = 0.0;
    for (int k = start[c]; k < start[c + 1]; ++k) s += coeff[k] * q[dof[k]];
    return s;
  }
};

/// What the force kernel reads beyond the connector batches, compiled once by
/// lay_out_kernel (core/assembler/kernel_layout.cpp) from the coordinate table,
/// T, the mass blocks and the body terms: the kernel's statements
/// (core/assembler/kernel_program.hpp), which both kernels follow, and the
/// values they read at run time.
struct KernelLayout {
  /// railcar::derivative's steps, and commit_step's (exact numerics: the
  /// coordinates and the laws with a memory; no steps if none has one).
  KernelProgram derivative, commit;

  /// The values (KernelValues), reduced to the independent DOFs: gravity per
  /// independent DOF; the body terms' coefficients (modal stiffness on q,
  /// damping on qd, through T^T); the `listing` lag's; the mass solve's 1x1
  /// blocks (1/m) and larger blocks (dense inverses, row-major, block after block).
  std::vector<double> gravity, body_coef, lag_coef, diag_inv, dense_inv;
  /// The full DOFs whose accelerations the `listing` lag reads (kept in Data::qdd_prev).
  std::vector<int> lag_cols;
};

/// One batch per connector type (components/connectors/connector_list.hpp).
/// Connector i reads coordinate coord[i * rows_per + r] for its row r
/// (centreplate: vertical then lateral) and its law's parameters
/// params[i * stride ..]: the schema keys in the law's `keys` order, then what
/// the law derives from them (connector_law.hpp). The parameters are data: the
/// compiled kernel reads them from here at run time, so a new value needs no
/// new kernel.
struct ConnectorBatch {
  ConnectorType type = ConnectorType::count;
  int count = 0;
  int rows_per = 1;
  int stride = 0;                  // doubles per instance (the law's `stored`)
  std::vector<int> coord;          // per row
  std::vector<int> rail;           // rail channel per connector (uses_rail: its row 0's rail), -1 if none
  /// The axle's right lateral rail channel per connector (uses_lateral_rail:
  /// Data::rail_y, rail_yd, track_curve; its left is the next), -1 if none. A
  /// law may have both rail and lateral_rail (a wheel's elastic contact).
  std::vector<int> lateral_rail;
  std::vector<double> params;      // per connector, `stride` each
  std::vector<int> law;            // the law's mode per connector (ClearanceLaw, SliderMemory, ...)
  std::vector<int> memory;         // friction laws: index into Data::slip; else -1
  /// A law that reads its wheels' loads (connector_law.hpp reads_wheel_loads):
  /// four per connector, the left wheel's contact's type and row-0 offset in
  /// Data::force, then the right's; -1 for an instance that reads none.
  /// Empty for a batch none of whose instances reads them.
  std::vector<int> load_from;
  /// Where connector i's loads come from, or nullptr if it reads none.
  const int* loads(int i) const {
    return load_from.empty() || load_from[static_cast<size_t>(i) * 4] < 0 ? nullptr
                                                                             : load_from.data() + static_cast<size_t>(i) * 4;
  }
  std::vector<std::string> names;  // for output and tests only

  double* p(int i) { return params.data() + static_cast<size_t>(i) * stride; }
  const double* p(int i) const { return params.data() + static_cast<size_t>(i) * stride; }
  /// Parameter `key` of connector i (by its schema key), for analyses and tests.
  double param(int i, const std::string& key) const;
  void set_param(int i, const std::string& key, double value);
};

/// Connectors whose law comes from a plugin (core/plugins/plugin_connectors.hpp):
/// evaluated after the built-in loops, once per instance, through the law's
/// function pointer (MuJoCo style). Instance i reads coordinate coord[i],
/// params [param_start[i], param_start[i+1]) and memory slots
/// [memory_start[i], memory_start[i+1]) of Data::plugin_memory.
struct PluginConnectorBatch {
  int count = 0;
  std::vector<int> coord, param_start{0}, memory_start{0};
  std::vector<double> params;
  std::vector<double (*)(const double*, double, double, double*)> force;
  /// The law's declared tangent and clearance (plugin ABI 3), nullptr where it declares none.
  std::vector<void (*)(const double*, double*, double*)> tangent;
  std::vector<double (*)(const double*, double)> clearance;
  std::vector<std::string> label;  // type, plugin and library, for messages
  std::vector<std::string> names;
};

/// A named point of a body (docs/assembly-format.md: a body's `points`, or a
/// carbody's default points): its displacement along +z and +y as coefficients
/// on the full DOFs, u = sum coeff * q[dof] (BodyModel::point: the sum over the
/// body's declared mode shapes, so a flexible body's bending moves it). Its
/// velocity and acceleration are the same sums over qd and qdd. Not read by the kernel.
struct BodyPoint {
  std::string body, name;         // channel `point.<body>.<name>.<vertical|lateral>`
  Eigen::Vector3d position;       // car frame [m]
  bool carbody = false;           // on a body with role "carbody": ride indices are computed there
  std::vector<int> vertical_dof, lateral_dof;
  std::vector<double> vertical_coeff, lateral_coeff;
  /// sum coeff * v[dof + offset] along one axis (offset 0: positions in y, nq: rates in y or accelerations in ydot).
  double along(bool lateral, const double* v, int offset) const {
    const std::vector<int>& d = lateral ? lateral_dof : vertical_dof;
    const std::vector<double>& c = lateral ? lateral_coeff : vertical_coeff;
    double s = 0.0;
    for (size_t k = 0; k < d.size(); ++k) s += c[k] * v[d[k] + offset];
    return s;
  }
};

struct Model {
  Numerics numerics = Numerics::exact;
  int nq = 0;  // full DOFs
  std::vector<std::string> dof_names;
  /// Per full DOF, as its body declares it (components/bodies/dof_kind.hpp):
  /// what the DOF is, and so its unit. Read these, never the names, for meaning.
  std::vector<DofKind> dof_kinds;
  std::vector<std::string> body_names;
  std::vector<int> body_dof_start, body_dof_count;

  // Per full DOF.
  std::vector<double> stiffness, damping, gravity_force, load_scale;

  // Kinematic constraints q_full = T q_indep: independent DOF j is full DOF
  // indep_full[j]; dependent DOF dep_full[i] = sum coef * q_indep[col] over
  // [dep_start[i], dep_start[i+1]).
  int ni = 0;
  std::vector<int> indep_full, dep_full, dep_start{0}, dep_col;
  std::vector<double> dep_coef;

  // Reduced mass matrix, factorised once, stored as dense inverses of its
  // independent blocks (connected components): block b covers independent
  // DOFs block_dof[block_start[b] .. block_start[b+1]) and its inverse starts
  // at block_inv[block_inv_start[b]] (row-major).
  std::vector<int> block_start{0}, block_dof, block_inv_start;
  std::vector<double> block_inv;

  // `listing` numerics: mass entries moved to the right-hand side with the
  // previous evaluation's accelerations (Q[lag_row] -= lag_value * qdd_prev[lag_col]).
  std::vector<int> lag_row, lag_col;
  std::vector<double> lag_value;

  CoordinateTable coords;
  KernelLayout kernel;
  std::array<ConnectorBatch, static_cast<int>(ConnectorType::count)> batches;
  PluginConnectorBatch plugin_connectors;
  /// Friction memory slots (Data::slip), one per instance of a friction law
  /// (slider_friction, variable_friction_wedge), in batch order.
  int slider_count = 0;
  /// Memory slots (Data::slip) of the friction laws with memory = integrated: the
  /// integrator advances them with their rates Data::slip_rate (core/integrator/rk4.cpp).
  std::vector<int> integrated_slip;

  // Rail channels: 2 per axle (right, left), axles front to back.
  int rail_channels = 0;
  /// Some law reads the rails' lateral channels (uses_lateral_rail on an axle):
  /// Data::rail_y, rail_yd have rail_channels entries and the integrator asks
  /// the rail input for them; otherwise they are empty and never sampled.
  bool lateral_rail = false;
  std::vector<double> axle_x;  // car-frame x of each axle [m]
  /// A run on track geometry (core/run/curved_track.hpp): Data::track_curve and
  /// track_gravity exist and the generic kernel reads them (the compiled kernel
  /// is not attached to such a Model). None: both are empty, nothing is read.
  std::shared_ptr<const TrackGeometry> track_geometry;

  // For tests, diagnostics and output (not used by the kernel).
  std::vector<BodyPoint> points;  // declared points, then carbodies' defaults (assembler.cpp)
  Eigen::MatrixXd mass;          // full consistent mass matrix (nq x nq)
  Eigen::MatrixXd T;             // constraint transformation (nq x ni)
  Eigen::MatrixXd reduced_mass;  // what is factorised (ni x ni)
  Eigen::VectorXd q0;            // initial positions from [initial_state]
  /// Initial slider memories (Data::slip at the start of a run); empty = all
  /// zero, the listing's XR1OLD = 0. A start at rest sets them to the memories
  /// that give the rest friction forces (core/analysis/rest_start.hpp).
  std::vector<double> slip0;

  // The layout-specialised kernel generated and compiled for this Model, if
  // attached (attach_compiled_kernel, core/kernel/compiled_kernel.hpp);
  // derivative() and commit_step() then run it. It bakes in the layout (indices,
  // geometry) and reads every connector parameter, mass, stiffness and gravity
  // term from the arrays above, so editing those needs no new kernel.
  std::shared_ptr<const CompiledKernel> compiled_kernel;

  /// Each body's origin along the car (x [m], car frame), in body_names order:
  /// where the constant curve puts the track under it (set_track_curve).
  std::vector<double> body_x;
  /// [solver] gravity [m/s^2], for the curve's body forces.
  double gravity = 9.81;
  /// The constant curve set by set_track_curve (0, 0: tangent track), and the
  /// gravity terms on level track it was applied to (empty until it is set).
  double curvature = 0.0, cant_angle = 0.0;
  std::vector<double> level_gravity;

  int dof(const std::string& name) const;  // -1 if absent
  /// The full DOF of `body` with the declared `kind` (the first, in the body's
  /// order), -1 if the body has none: `body_dof("carbody", DofKind::rotation(Axis::x))`
  /// is the carbody's roll whatever its name.
  int body_dof(const std::string& body, const DofKind& kind) const;
  /// The body a full DOF belongs to (index into body_names).
  int body_of(int dof) const;
  const char* dof_unit(int dof) const { return dof_kinds[static_cast<size_t>(dof)].unit(); }
  const ConnectorBatch& batch(ConnectorType t) const { return batches[static_cast<int>(t)]; }
  /// (type, index in batch) of a named connector; type count if absent.
  std::pair<ConnectorType, int> connector(const std::string& name) const;
};

/// Writes the running speed V [m/s] into every connector whose law reads it
/// (its speed_slot, connector_law.hpp: the creep law's creepages are velocities
/// over V). The assembler sets [solver] speed; whoever runs a copy of a Model
/// at another speed (a sweep case, `railcar stability`) sets that one. A
/// parameter value, so an attached compiled kernel stays valid.
void set_running_speed(Model& m, double speed);

/// Puts the car on a constant curve of curvature k [1/m] and cant angle theta
/// [rad] at running speed V (docs/curving.md, "The constant curve in the model";
/// signs: core/rail/track_geometry.hpp). The DOFs are then measured in the
/// frame of the track's tangent at the car's centre (x = 0), turning with the
/// car around the curve:
/// - every body feels the d'Alembert force of the curve in the track plane,
///   -M u_y (V^2 k cos theta - g sin theta) laterally (u_y: a unit lateral
///   translation of every body, M the consistent mass matrix, so a body whose
///   lateral DOF is not at its centre of mass also gets the moment), and its
///   gravity scaled from g to g cos theta + V^2 k sin theta normal to the track;
/// - the wheel/rail laws that declare a curve_slot read the curvature and the
///   track centre line's offset k x^2 / 2 and heading k x at their wheelset's x:
///   they measure the wheelset against the track under it (the versine and the
///   radial direction) and add the curve's yaw rate V k to the wheelset's.
/// Every other connector measures between bodies as on tangent track: in this
/// frame a body at x that follows the track sits k x^2 / 2 off the chord and is
/// yawed k x, which is what its connectors see. k = theta = 0 restores the
/// tangent track's values exactly. Set the speed first (set_running_speed);
/// this reads V only for the centripetal term.
void set_track_curve(Model& m, double curvature, double cant_angle, double speed);

/// One friction element: an instance of a law with a memory (slider_friction,
/// variable_friction_wedge).
struct FrictionElement {
  ConnectorType type;
  int index;  // in its batch
  int slot;   // its memory, Data::slip[slot]
  int coord;
};
/// Every friction element of m, in memory-slot order.
std::vector<FrictionElement> friction_elements(const Model& m);

/// The number of force rows of each connector type (count * rows_per): the
/// layout of Data::force, which the compiled kernel bakes in.
std::array<size_t, ConnectorForces::kTypes> force_rows(const Model& m);

/// Mutable evaluation data.
struct Data {
  std::vector<double> slip;        // slider memories (committed)
  std::vector<double> slip_trial;  // exact numerics: this evaluation's candidate memories
  std::vector<double> slip_rate;   // integrated sliders: ds/dt of this evaluation (others untouched)
  std::vector<double> qdd_prev;    // previous evaluation's accelerations (listing lag)
  std::vector<double> rail_z, rail_zd;
  std::vector<double> rail_y, rail_yd;  // lateral rail channels (Model::lateral_rail; empty otherwise)
  /// Model::track_geometry only (empty otherwise): per axle the track's curve in
  /// the frame that follows the car (LawInput::curve: k_f, offset, heading,
  /// offset rate; 4 per axle, axle a's at 2 * its right rail channel), and the
  /// gravity terms per independent DOF with the curve's body forces, which the
  /// kernel then reads instead of KernelLayout::gravity. Written by the rail
  /// input at each of its samples (core/run/curved_track.hpp).
  std::vector<double> track_curve, track_gravity;
  std::vector<double> Qi, qddi;  // scratch: reduced generalised forces and accelerations
  std::vector<double> coord_x, coord_v, coord_f;  // per coordinate: value, rate, summed force
  std::vector<double> plugin_memory;               // plugin connector laws' memory (zero at the start)
  std::vector<double> plugin_force;                // per plugin connector, last evaluation
  ConnectorForces force;  // per type and row, last evaluation (connector_forces.hpp)
  GeneratedBinding kernel_binding;  // the compiled kernel's view of a Model and this Data (kernel_binding.hpp)

  explicit Data(const Model& m);
  Data() = default;
};

}  // namespace railcar
