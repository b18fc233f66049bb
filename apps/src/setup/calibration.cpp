#include "brash/app/setup/calibration.h"

#include <algorithm>
#include <cmath>
#include <sstream>

#include "brash/app/errors.h"

namespace brash::app {
namespace {

// Distinct values of v (to within `tol`), sorted.
std::vector<double> distinct(std::vector<double> v, double tol) {
  std::sort(v.begin(), v.end());
  std::vector<double> out;
  for (double x : v)
    if (out.empty() || x - out.back() > tol) out.push_back(x);
  return out;
}

double nearest(const std::vector<double>& values, double x) {
  double best = values.front();
  for (double v : values)
    if (std::abs(v - x) < std::abs(best - x)) best = v;
  return best;
}

}  // namespace

CalibrationProbe::CalibrationProbe(const CalibrationSpec& spec, double radius, dem::LatticeBody& sample,
                                   dem::ParticleId& next_id)
    : spec_(spec) {
  const double tol = 0.1 * radius;
  std::vector<double> xs, ys, zs;
  for (const dem::SphereInit& s : sample.spheres) {
    xs.push_back(s.position.x());
    ys.push_back(s.position.y());
    zs.push_back(s.position.z());
  }
  if (xs.empty()) throw InputError(spec.where + ": the calibration sample holds no spheres");
  const std::vector<double> cx = distinct(xs, tol), cy = distinct(ys, tol), cz = distinct(zs, tol);
  const double z_bot = cz.front(), z_top = cz.back();
  if (cz.size() < 2)
    throw InputError(spec.where + ": the calibration sample needs at least 2 layers (ice.0.layers)");
  width_ = double(cy.size()) * 2.0 * radius;
  depth_ = double(cx.size()) * 2.0 * radius;
  height_ = double(cz.size()) * 2.0 * radius;
  gauge_ = z_top - z_bot;
  auto same = [tol](double a, double b) { return std::abs(a - b) < tol; };

  if (spec.test == "compression") {
    for (dem::SphereInit& s : sample.spheres) {
      if (same(s.position.z(), z_top)) {
        s.fixed = true;
        top_.push_back(s.id);
      } else if (same(s.position.z(), z_bot)) {
        s.fixed = true;
        bottom_.push_back(s.id);
      }
      if (s.fixed) s.velocity = dem::Vec3::Zero();
    }
    loader_ = top_;
    ref_a_ = z_top;
    ref_b_ = z_bot;
    return;
  }
  // Three-point bending along x.
  const double xc = 0.5 * (cx.front() + cx.back());
  const double x_mid = nearest(cx, xc);
  // Supports symmetric about the loaded column (with an even number of columns it is the one just below
  // the centre).
  const double x_a = nearest(cx, x_mid - 0.5 * spec.span), x_b = nearest(cx, x_mid + 0.5 * spec.span);
  span_ = x_b - x_a;
  if (!(x_a > cx.front() - tol && x_b < cx.back() + tol) || spec.span > cx.back() - cx.front() + tol ||
      span_ < 4.0 * radius) {
    std::ostringstream os;
    os << spec.where << ": calibration.span: " << spec.span
       << " m does not fit the sample (column centres from " << cx.front() << " to " << cx.back()
       << " m along x); expected a span between 4R and the sample's length";
    throw InputError(os.str());
  }
  std::vector<dem::SphereInit> added;
  auto fixture = [&](const dem::SphereInit& s, double dz) {
    dem::SphereInit f;
    f.id = next_id++;
    f.position = s.position + dem::Vec3(0, 0, dz);
    f.radius = s.radius;
    f.material = s.material;
    f.fixed = true;
    added.push_back(f);
    return f.id;
  };
  for (const dem::SphereInit& s : sample.spheres) {
    const bool bottom = same(s.position.z(), z_bot), top = same(s.position.z(), z_top);
    if (bottom && same(s.position.x(), x_mid)) mid_.push_back(s.id);
    if (bottom && (same(s.position.x(), x_a) || same(s.position.x(), x_b))) {
      support_.push_back(s.id);
      fixture(s, -2.0 * s.radius);
    }
    if (top && same(s.position.x(), x_mid)) loader_.push_back(fixture(s, 2.0 * s.radius));
  }
  sample.spheres.insert(sample.spheres.end(), added.begin(), added.end());
  ref_a_ = z_bot;  // both measured groups start on the bottom layer
  ref_b_ = z_bot;
}

void CalibrationProbe::drive(dem::DemSystem& system) const {
  const double t = system.time() + 0.5 * system.dt();
  const double T = spec_.ramp_time;
  const double speed = T > 0.0 && t < T ? spec_.rate * 0.5 * (1.0 - std::cos(M_PI * t / T)) : spec_.rate;
  dem::ParticleStore& P = system.particles();
  for (dem::ParticleId id : loader_) P.v[std::size_t(system.index_of(id))] = dem::Vec3(0.0, 0.0, -speed);
}

double CalibrationProbe::mean_z(const dem::DemSystem& s, const std::vector<dem::ParticleId>& ids) const {
  double z = 0.0;
  for (dem::ParticleId id : ids) z += s.particles().x[std::size_t(s.index_of(id))].z();
  return z / double(ids.size());
}

CalibrationProbe::Sample CalibrationProbe::measure(const dem::DemSystem& system) {
  Sample r;
  for (dem::ParticleId id : loader_) r.force += system.particles().f[std::size_t(system.index_of(id))].z();
  if (spec_.test == "compression") {
    r.displacement = (ref_a_ - mean_z(system, top_)) - (ref_b_ - mean_z(system, bottom_));
    r.stress = r.force / (width_ * depth_);
    r.strain = r.displacement / gauge_;
  } else {
    r.displacement = (ref_a_ - mean_z(system, mid_)) - (ref_b_ - mean_z(system, support_));
    r.stress = 3.0 * r.force * span_ / (2.0 * width_ * height_ * height_);
    r.strain = 6.0 * r.displacement * height_ / (span_ * span_);
  }
  samples_.push_back(r);
  if (r.stress > peak_) {
    peak_ = r.stress;
    peak_at_ = samples_.size() - 1;
  }
  if (system.n_bonds_broken() > 0 && peak_ > 0.0 && r.stress < 0.5 * peak_) done_ = true;
  return r;
}

CalibrationResult CalibrationProbe::result(const dem::DemSystem& system) const {
  CalibrationResult c;
  c.test = spec_.test;
  c.span = span_;
  c.width = width_;
  c.depth = depth_;
  c.height = height_;
  c.gauge = gauge_;
  c.strength = peak_;
  c.failed = done_;
  c.bonds_broken = system.n_bonds_broken();
  if (samples_.empty()) return c;
  const Sample& p = samples_[peak_at_];
  c.strain_at_peak = p.strain;
  c.peak_force = p.force;
  // E: least-squares line σ = a + E·ε through the rising branch between 10 % and 50 % of the peak
  // (the start is the loader's seating and ramp).
  double n = 0, sx = 0, sy = 0, sxx = 0, sxy = 0;
  for (std::size_t k = 0; k <= peak_at_; ++k) {
    const Sample& s = samples_[k];
    if (s.stress < 0.1 * peak_ || s.stress > 0.5 * peak_) continue;
    n += 1;
    sx += s.strain;
    sy += s.stress;
    sxx += s.strain * s.strain;
    sxy += s.strain * s.stress;
  }
  const double den = n * sxx - sx * sx;
  c.youngs_modulus = n >= 3 && den > 0.0 ? (n * sxy - sx * sy) / den : 0.0;
  return c;
}

void CalibrationProbe::archive_state(dem::StateArchive& ar) {
  std::vector<double> flat;
  if (!ar.loading())
    for (const Sample& s : samples_) flat.insert(flat.end(), {s.displacement, s.force, s.stress, s.strain});
  ar.doubles("calibration/samples", flat);
  if (ar.loading()) {
    samples_.resize(flat.size() / 4);
    for (std::size_t k = 0; k < samples_.size(); ++k)
      samples_[k] = Sample{flat[4 * k], flat[4 * k + 1], flat[4 * k + 2], flat[4 * k + 3]};
  }
  ar.value("calibration/peak", peak_);
  std::int64_t at = std::int64_t(peak_at_);
  ar.value("calibration/peak_at", at);
  peak_at_ = std::size_t(at);
  ar.value("calibration/done", done_);
}

}  // namespace brash::app
