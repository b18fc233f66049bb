#include "brash/coupling/waterline.h"

#include <cmath>

namespace brash::coupling {

WaterlineMonitor::WaterlineMonitor(WaterlineSettings s) : s_(std::move(s)) {
  const std::size_t n = std::size_t(std::max(1, s_.sectors));
  force_time_.assign(n, 0.0);
  excursion_.assign(n, 0.0);
  abrasion_.assign(n, 0.0);
  step_force_.assign(n, 0.0);
  step_slide_.assign(n, 0.0);
}

std::vector<double> WaterlineMonitor::sector_angles() const {
  std::vector<double> a(force_time_.size());
  for (std::size_t k = 0; k < a.size(); ++k) a[k] = (double(k) + 0.5) * 360.0 / double(a.size());
  return a;
}

void WaterlineMonitor::accumulate(const std::vector<ContactRecord>& contacts, double dt) {
  const std::size_t n = force_time_.size();
  const double arc = 2.0 * M_PI * s_.outer_radius / double(n);
  std::fill(step_force_.begin(), step_force_.end(), 0.0);
  std::fill(step_slide_.begin(), step_slide_.end(), 0.0);
  bool any = false;
  for (const ContactRecord& c : contacts) {
    if (std::abs(c.point.z() - s_.z) > 0.5 * s_.band) continue;
    // Outer skin: the contact normal (structure → particle) points away from the axis.
    const double r = std::hypot(c.point.x(), c.point.y());
    if (r <= 0.0 || (c.normal.x() * c.point.x() + c.normal.y() * c.point.y()) <= 0.0) continue;
    double angle = std::atan2(c.point.y(), c.point.x()) * 180.0 / M_PI;
    if (angle < 0.0) angle += 360.0;
    const std::size_t k = std::min(n - 1, std::size_t(angle / (360.0 / double(n))));
    step_force_[k] += c.normal_force;
    step_slide_[k] += c.slip.norm() * dt;
    any = true;
  }
  duration_ += dt;
  if (!any) return;
  for (std::size_t k = 0; k < n; ++k) {
    force_time_[k] += step_force_[k] * dt;
    excursion_[k] += step_slide_[k];
    if (s_.law && step_slide_[k] > 0.0) {
      const double p = step_force_[k] / (arc * s_.band);
      abrasion_[k] += std::max(0.0, s_.law->rate(p, s_.ice_temperature)) * step_slide_[k];
    }
  }
}

std::vector<double> WaterlineMonitor::take_pressure() {
  const double arc = 2.0 * M_PI * s_.outer_radius / double(force_time_.size());
  std::vector<double> p(force_time_.size(), 0.0);
  if (duration_ > 0.0)
    for (std::size_t k = 0; k < p.size(); ++k) p[k] = force_time_[k] / (duration_ * arc * s_.band);
  std::fill(force_time_.begin(), force_time_.end(), 0.0);
  duration_ = 0.0;
  return p;
}

void WaterlineMonitor::archive_state(dem::StateArchive& ar) {
  ar.doubles("waterline/force_time", force_time_);
  ar.value("waterline/duration", duration_);
  ar.doubles("waterline/excursion", excursion_);
  ar.doubles("waterline/abrasion", abrasion_);
}

}  // namespace brash::coupling
