// The elastic normal contact (elastic_contact.hpp, docs/lateral.md "Elastic
// normal contact"): Hertz at every penetrating branch of both wheels.
#include "core/contact/elastic_contact.hpp"

#include <cmath>
#include <stdexcept>

#include "core/contact/hertz.hpp"
#include "core/contact/illinois.hpp"

namespace railcar::contact {

ElasticForces elastic_normal_forces(const WheelGapTable& table, const ElasticMaterial& material, double y, double h,
                                    double roll) {
  ElasticForces f;
  for (WheelSide side : {WheelSide::left, WheelSide::right}) {
    const bool left = side == WheelSide::left;
    for (ContactBranch b : {ContactBranch::flange, ContactBranch::tread, ContactBranch::field}) {
      if (!table.has_branch(b)) continue;
      const WheelGapTable::BranchValue v = table.branch(b, y, roll, side);
      if (!v.valid) continue;
      const double dv = -(v.contact.gap + h);
      if (!(dv > 0.0)) continue;
      ElasticPoint q;
      q.side = side;
      q.branch = b;
      q.contact = v.contact;
      q.vertical_penetration = dv;
      const double th = v.contact.contact_angle;
      q.normal_penetration = dv * std::cos(th);
      ContactPoint hc = v.contact;
      if (std::isinf(hc.rail_curvature)) hc.rail_curvature = 1.0 / material.knife_edge_crown_radius;
      const RelativeCurvatures k = relative_curvatures(hc);
      if (!(k.A > 0.0 && k.B > 0.0)) {
        f.hertzian = false;  // conformal: no Hertz ellipse (reported)
        f.points.push_back(q);
        continue;
      }
      q.approach_per_newton = hertz_ellipse(k.A, k.B, 1.0, material.young, material.poisson).approach;
      const double r = q.normal_penetration / q.approach_per_newton;
      q.normal_force = r * std::sqrt(r);
      const double fy = (left ? -1.0 : 1.0) * q.normal_force * std::sin(th), fz = q.normal_force * std::cos(th);
      f.Fy += fy;
      f.Fz += fz;
      f.Mx += (v.contact.lateral - y) * fz - (v.contact.height - h) * fy;
      f.points.push_back(q);
    }
  }
  return f;
}

double elastic_height_for_load(const WheelGapTable& table, const ElasticMaterial& material, double y, double roll,
                               double W) {
  if (!(W > 0.0)) throw std::domain_error("the vertical load must be positive");
  const double top = -std::fmin(table.at(y, roll, WheelSide::left).contact.gap,
                                table.at(y, roll, WheelSide::right).contact.gap);
  const auto f = [&](double h) { return elastic_normal_forces(table, material, y, h, roll).Fz - W; };
  double lo = top, flo = -W, d = 1e-6;
  double hi = top - d, fhi = f(hi);
  while (fhi < 0.0) {
    lo = hi, flo = fhi;
    d *= 2.0;
    if (d > 0.1) throw std::domain_error("no height of the wheelset carries the load");
    hi = top - d, fhi = f(hi);
  }
  return illinois_root(f, lo, hi, flo, fhi, 1e-13, 0.0, 300);
}

ElasticRest elastic_rest(const WheelGapTable& table, const ElasticMaterial& material, double y, double W,
                         double roll_guess) {
  const auto m = [&](double r) {
    return elastic_normal_forces(table, material, y, elastic_height_for_load(table, material, y, r, W), r).Mx;
  };
  double w = 5e-5, a = roll_guess - w, b = roll_guess + w, fa = m(a), fb = m(b);
  while ((fa > 0.0) == (fb > 0.0)) {
    w *= 2.0;
    if (w > 0.1) throw std::domain_error("no roll of the wheelset balances its roll moment");
    a = roll_guess - w, b = roll_guess + w, fa = m(a), fb = m(b);
  }
  ElasticRest out;
  out.roll = illinois_root(m, a, b, fa, fb, 1e-13, 0.0, 300);
  out.h = elastic_height_for_load(table, material, y, out.roll, W);
  out.forces = elastic_normal_forces(table, material, y, out.h, out.roll);
  return out;
}

}  // namespace railcar::contact
