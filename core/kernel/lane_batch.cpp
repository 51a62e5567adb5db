#include "core/kernel/lane_batch.hpp"

#include <algorithm>
#include <cstring>
#include <stdexcept>

#include "components/connectors/connector_types.hpp"
#include "core/kernel/kernel_codegen.hpp"

namespace railcar {

std::string lane_mismatch(const Model& first, const Model& m) {
  if (&first == &m) return "";
  if (first.plugin_connectors.force != m.plugin_connectors.force) return "its plugin laws are not the batch's";
  if (generate_kernel_source(first) != generate_kernel_source(m)) return "its layout is not the batch's";
  return "";
}

std::string lanes_do_not_pay(const Model& m) {
  if (m.plugin_connectors.count > 0)
    return "its plugin law '" + m.plugin_connectors.names[0] + "' runs once per lane";
  for (const ConnectorBatch& b : m.batches)
    if (b.count > 0 && !connector_info(b.type).lane_ready)
      return std::string("its ") + connector_info(b.type).name + " law ('" + b.names[0] +
             "') is not lane ready and runs once per lane";
  return "";
}

int auto_lanes(const Model& m, std::string* why) {
  std::string reason;
  int w = native_lanes();
  if (!m.compiled_kernel) reason = "the generic kernel has no lanes";
  else if (w == 0) reason = "this CPU has no AVX2 (or RAILCAR_KERNEL_PORTABLE is set), so lanes do not pay";
  else reason = lanes_do_not_pay(m);
  if (!reason.empty()) w = 1;
  if (why) *why = reason;
  return w;
}

LaneConstants lane_constants_of(const std::vector<const Model*>& models) {
  if (models.empty()) return LaneConstants::interleaved;
  const std::vector<double> first = pack_kernel_constants(*models[0]);
  for (size_t l = 1; l < models.size(); ++l) {
    const std::vector<double> p = pack_kernel_constants(*models[l]);
    // Bit for bit (memcmp): 0.0 and -0.0, or two NaNs, are not the same value here.
    if (p.size() != first.size() ||
        (!p.empty() && std::memcmp(p.data(), first.data(), p.size() * sizeof(double)) != 0))
      return LaneConstants::interleaved;
  }
  return LaneConstants::shared;
}

namespace {

/// a's n elements per lane into [index][lane] at lane l.
void put(std::vector<double>& to, int w, int l, const std::vector<double>& a) {
  for (size_t i = 0; i < a.size(); ++i) to[i * w + l] = a[i];
}
void take(const std::vector<double>& from, int w, int l, std::vector<double>& a) {
  for (size_t i = 0; i < a.size(); ++i) a[i] = from[i * w + l];
}

}  // namespace

LaneBatch::LaneBatch(std::shared_ptr<const LaneKernel> kernel, const std::vector<const Model*>& models)
    : kernel_(std::move(kernel)), models_(models), w_(kernel_ ? kernel_->lanes : 0) {
  if (!kernel_ || models_.empty() || cases() > w_) throw std::logic_error("a lane batch of 1 to W models");
  const Model& m0 = *models_[0];
  const size_t W = static_cast<size_t>(w_);
  const int nk = kernel_constants(m0).size;
  const bool shared = kernel_->constants == LaneConstants::shared;
  if (shared && lane_constants_of(models_) != LaneConstants::shared)
    throw std::logic_error("a lane kernel of shared constants for lanes whose constants differ");
  packs_.resize(W);
  constants_.assign(static_cast<size_t>(nk) * (shared ? 1 : W), 0.0);
  plugin_memory.resize(W);
  for (int l = 0; l < w_; ++l) {
    const Model& m = l < cases() ? *models_[l] : m0;
    packs_[l] = pack_kernel_constants(m);
    if (!shared) put(constants_, w_, l, packs_[l]);
    else if (l == 0) constants_ = packs_[0];
    plugin_memory[l].assign(m0.plugin_connectors.memory_start.back(), 0.0);
    pack_ptr_.push_back(packs_[l].data());
    plugin_params_.push_back(m.plugin_connectors.params.data());
  }
  const Data d(m0);
  slip.assign(d.slip.size() * W, 0.0);
  slip_trial = slip_rate = slip;
  qdd_prev.assign(d.qdd_prev.size() * W, 0.0);
  rail_z.assign(d.rail_z.size() * W, 0.0);
  rail_zd = rail_z;
  rail_y.assign(d.rail_y.size() * W, 0.0);
  rail_yd = rail_y;
  force.assign(d.force.all().size() * W, 0.0);
  plugin_force.assign(d.plugin_force.size() * W, 0.0);
  failed_.assign(W, -1);
  failure_.resize(W);
  for (int l = 0; l < cases(); ++l) {
    gather(l, Data(*models_[l]));
    active |= 1u << l;
  }
  bind();
}

void LaneBatch::bind() {
  for (int l = 0; l < w_; ++l) plugin_memory_ptr_.push_back(plugin_memory[l].data());
  RailcarLaneData& g = data_;
  g.constants = constants_.data();
  g.lane_constants = pack_ptr_.data();
  g.slip = slip.data();
  g.slip_trial = slip_trial.data();
  g.slip_rate = slip_rate.data();
  g.qdd_prev = qdd_prev.data();
  g.rail_z = rail_z.data();
  g.rail_zd = rail_zd.data();
  g.rail_y = rail_y.data();
  g.rail_yd = rail_yd.data();
  g.force = force.data();
  g.plugin_memory = plugin_memory_ptr_.data();
  g.plugin_force = plugin_force.data();
  g.plugin_params = plugin_params_.data();
  g.plugin_law = models_[0]->plugin_connectors.force.data();
  g.plugin_caught = &LaneBatch::caught;
  g.host = this;
}

void LaneBatch::caught(void* host, int lane, int connector) {
  auto* b = static_cast<LaneBatch*>(host);
  if (b->failed_[lane] >= 0) return;  // the first failure is the one the scalar kernel reports
  b->failed_[lane] = connector;
  b->failed_lanes_ |= 1u << lane;
  b->failure_[lane] = std::current_exception();
}

void LaneBatch::derivative(const double* y, double* ydot) {
  data_.active = active;
  kernel_->derivative(y, ydot, &data_);
}

void LaneBatch::commit(const double* y) {
  if (models_[0]->kernel.commit.steps.empty()) return;  // as commit_step: nothing to commit
  data_.active = active;
  kernel_->commit(y, &data_);
}

void LaneBatch::rethrow_failure(int l) const {
  if (failed_[l] < 0) throw std::logic_error("no plugin failure in this lane");
  try {
    std::rethrow_exception(failure_[l]);
  } catch (...) {
    rethrow_plugin_failure(*models_[l], failed_[l]);
  }
}

void LaneBatch::gather(int l, const Data& d) {
  put(slip, w_, l, d.slip);
  put(slip_trial, w_, l, d.slip_trial);
  put(slip_rate, w_, l, d.slip_rate);
  put(qdd_prev, w_, l, d.qdd_prev);
  put(rail_z, w_, l, d.rail_z);
  put(rail_zd, w_, l, d.rail_zd);
  put(rail_y, w_, l, d.rail_y);
  put(rail_yd, w_, l, d.rail_yd);
  put(plugin_force, w_, l, d.plugin_force);
  const std::span<const double> f = d.force.all();
  for (size_t i = 0; i < f.size(); ++i) force[i * w_ + l] = f[i];
  std::copy(d.plugin_memory.begin(), d.plugin_memory.end(), plugin_memory[l].begin());  // bound: kept in place
}

void LaneBatch::gather_rails(int l, const Data& d) {
  put(rail_z, w_, l, d.rail_z);
  put(rail_zd, w_, l, d.rail_zd);
  put(rail_y, w_, l, d.rail_y);
  put(rail_yd, w_, l, d.rail_yd);
}

void LaneBatch::scatter(int l, Data& d) const {
  take(slip, w_, l, d.slip);
  take(slip_trial, w_, l, d.slip_trial);
  take(slip_rate, w_, l, d.slip_rate);
  take(qdd_prev, w_, l, d.qdd_prev);
  take(plugin_force, w_, l, d.plugin_force);
  // The rails too: a lane-wide rail update (RailInput::update_lanes) writes
  // them into the batch only.
  take(rail_z, w_, l, d.rail_z);
  take(rail_zd, w_, l, d.rail_zd);
  take(rail_y, w_, l, d.rail_y);
  take(rail_yd, w_, l, d.rail_yd);
  const std::span<double> f = d.force.all();
  for (size_t i = 0; i < f.size(); ++i) f[i] = force[i * w_ + l];
  d.plugin_memory = plugin_memory[l];
}

}  // namespace railcar
