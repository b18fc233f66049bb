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
  const bool notched = spec.test == "notched_bending";
  const double xc = 0.5 * (cx.front() + cx.back());
  // The loaded columns: the middle one, or with an even number of columns (notched_bending) the two
  // either side of mid-span, between which the pre-crack lies.
  const double x_mid = nearest(cx, xc);
  if (notched && cx.size() % 2 != 0) {
    std::ostringstream os;
    os << spec.where
       << ": calibration.test = \"notched_bending\" needs an even number of columns along x, so "
       << "that mid-span falls between two (the sample has " << cx.size() << "; make the region's x length "
       << "an even number of sphere diameters)";
    throw InputError(os.str());
  }
  auto loaded = [&](double x) { return notched ? std::abs(x - xc) < 1.5 * radius : same(x, x_mid); };
  // Supports symmetric about mid-span (bending: about the loaded column, with an even number of
  // columns the one just below the centre).
  const double centre = notched ? xc : x_mid;
  const double x_a = nearest(cx, centre - 0.5 * spec.span), x_b = nearest(cx, 2.0 * centre - x_a);
  span_ = x_b - x_a;
  if (!(x_a > cx.front() - tol && x_b < cx.back() + tol) || spec.span > cx.back() - cx.front() + tol ||
      span_ < 4.0 * radius) {
    std::ostringstream os;
    os << spec.where << ": calibration.span: " << spec.span
       << " m does not fit the sample (column centres from " << cx.front() << " to " << cx.back()
       << " m along x); expected a span between 4R and the sample's length";
    throw InputError(os.str());
  }
  if (notched) {
    // The pre-crack: the bonds across mid-span of the layers whose centres lie within notch_depth of the
    // bottom face. Srawley's K calibration (result()) is for S/W = 4.
    const int notch_layers = int(std::lround(spec.notch_depth / (2.0 * radius)));
    const int n_layers = int(cz.size());
    if (notch_layers < 1 || notch_layers > n_layers - 1) {
      std::ostringstream os;
      os << spec.where << ": calibration.notch_depth: " << spec.notch_depth << " m is " << notch_layers
         << " of the sample's " << n_layers << " layers (" << 2.0 * radius << " m each); expected 1 to "
         << n_layers - 1 << " layers";
      throw InputError(os.str());
    }
    if (span_ / height_ < 3.5 || span_ / height_ > 4.5) {
      std::ostringstream os;
      os << spec.where << ": calibration.span: the supports are " << span_ << " m apart, " << span_ / height_
         << " × the depth " << height_ << " m; notched_bending uses the K calibration of a span of 4 depths "
         << "(Srawley 1976), expected 3.5–4.5 depths";
      throw InputError(os.str());
    }
    notch_ = double(notch_layers) * 2.0 * radius;
    const double z_cut = z_bot - radius + notch_;
    dem::ParticleId max_id = 0;
    for (const dem::SphereInit& s : sample.spheres) max_id = std::max(max_id, s.id);
    const auto n_ids = std::size_t(max_id) + 1;
    std::vector<char> below(n_ids, 0), left(n_ids, 0), right(n_ids, 0);
    for (const dem::SphereInit& s : sample.spheres) {
      const auto k = std::size_t(s.id);
      below[k] = s.position.z() < z_cut;
      left[k] = same(s.position.x(), xc - radius);
      right[k] = same(s.position.x(), xc + radius);
    }
    std::erase_if(sample.bonds, [&](const dem::BondRequest& b) {
      const auto a = std::size_t(b.a), c = std::size_t(b.b);
      return below[a] && below[c] && ((left[a] && right[c]) || (left[c] && right[a]));
    });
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
    if (bottom && loaded(s.position.x())) mid_.push_back(s.id);
    if (bottom && (same(s.position.x(), x_a) || same(s.position.x(), x_b))) {
      support_.push_back(s.id);
      fixture(s, -2.0 * s.radius);
    }
    if (top && loaded(s.position.x())) loader_.push_back(fixture(s, 2.0 * s.radius));
  }
  sample.spheres.insert(sample.spheres.end(), added.begin(), added.end());
  ref_a_ = z_bot;  // both measured groups start on the bottom layer
  ref_b_ = z_bot;
  loader_z0_ = z_top + 2.0 * radius;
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
  if (spec_.test == "notched_bending") {
    // Broken through: the load has stayed below 1 % of its peak over a quarter of the loader's travel
    // at the peak (the work of fracture needs the whole tail; a moment without contact is not the end).
    const double travel = loader_z0_ - mean_z(system, loader_);
    if (r.stress >= peak_ && peak_ > 0.0) peak_travel_ = travel;
    if (system.n_bonds_broken() == 0 || peak_ <= 0.0 || r.stress >= 0.01 * peak_) {
      quiet_from_ = -1.0;
    } else {
      if (quiet_from_ < 0.0) quiet_from_ = travel;
      if (travel - quiet_from_ >= 0.25 * peak_travel_) done_ = true;
    }
  } else if (system.n_bonds_broken() > 0 && peak_ > 0.0 && r.stress < 0.5 * peak_) {
    done_ = true;
  }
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
  if (spec_.test == "notched_bending") {
    c.notch_depth = notch_;
    c.ligament = height_ - notch_;
    // K_Q = F_max·S/(b·W^{3/2})·f(α), α = a/W, the single-edge-notched beam in three-point bending at
    // S/W = 4 (Srawley 1976, Int. J. Fract. 12:475–476; ASTM E399), and the work of fracture
    // G_F = W/(b·(W − a)) with W the loader's whole work (RILEM TC 50-FMC 1985, Hillerborg).
    const double a = notch_ / height_;
    const double f = 3.0 * std::sqrt(a) * (1.99 - a * (1.0 - a) * (2.15 - 3.93 * a + 2.7 * a * a)) /
                     (2.0 * (1.0 + 2.0 * a) * std::pow(1.0 - a, 1.5));
    c.fracture_toughness = c.peak_force * span_ / (width_ * std::pow(height_, 1.5)) * f;
    const dem::EnergyReport e = system.energy();
    c.work_of_fracture = e.external_work / (width_ * c.ligament);
    c.fracture_energy = e.fracture / (width_ * c.ligament);
  }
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
  if (spec_.test == "notched_bending") {
    ar.value("calibration/quiet_from", quiet_from_);
    ar.value("calibration/peak_travel", peak_travel_);
  }
}

}  // namespace brash::app
