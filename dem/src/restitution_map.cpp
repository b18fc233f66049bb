// Restitution ↔ damping mapping with force clipping (docs/design/PHYSICS.md §1.1).
// Sources: Schwager & Pöschel (2007), "Coefficient of restitution and linear–dashpot model revisited",
// Granular Matter 9:465–469 (linear law, closed form); Tsuji, Tanaka & Ishida (1992), Powder Technol.
// 71:239 (the δ^{1/4} damping of the Hertz law, whose restitution is independent of impact speed).
#include "brash/dem/restitution_map.h"

#include "brash/dem/contact_law_registry.h"

#include <cmath>
#include <map>
#include <mutex>
#include <stdexcept>
#include <string>
#include <utility>

namespace brash::dem {

double clipped_restitution(LawKind law, double gamma) {
  if (gamma < 0.0) throw std::invalid_argument("clipped_restitution: negative damping ratio");
  // RK4 on (x, v) with x'' = −f(x, x'). The step is fine enough for 1e-9 in e (see the unit test,
  // which compares against the closed form for the linear law and halves the step for Hertz).
  const double h = gamma > 2.0 ? 2.0e-5 / gamma : 2.0e-5;
  const RestitutionForce force = restitution_force(law);
  double x = 0.0, v = 1.0, f_prev = force(gamma, x, v);
  for (long step = 0; step < 100000000L; ++step) {
    const double k1x = v, k1v = -force(gamma, x, v);
    const double k2x = v + 0.5 * h * k1v, k2v = -force(gamma, x + 0.5 * h * k1x, v + 0.5 * h * k1v);
    const double k3x = v + 0.5 * h * k2v, k3v = -force(gamma, x + 0.5 * h * k2x, v + 0.5 * h * k2v);
    const double k4x = v + h * k3v, k4v = -force(gamma, x + h * k3x, v + h * k3v);
    const double x_new = x + h / 6.0 * (k1x + 2.0 * k2x + 2.0 * k3x + k4x);
    const double v_new = v + h / 6.0 * (k1v + 2.0 * k2v + 2.0 * k3v + k4v);
    const double f_new = force(gamma, x_new, v_new);
    if (f_new <= 0.0 || x_new <= 0.0) {
      // End of contact between the two states: interpolate the rebound speed where the force (or,
      // without damping, the overlap) reaches zero.
      double s;
      if (f_new <= 0.0 && f_prev > 0.0) {
        s = f_prev / (f_prev - f_new);
      } else {
        s = x / (x - x_new);
      }
      return -(v + s * (v_new - v));
    }
    x = x_new;
    v = v_new;
    f_prev = f_new;
  }
  throw std::runtime_error("clipped_restitution: contact did not end");
}

double clipped_restitution_linear_closed_form(double gamma) {
  // ω0 = 1, η = γ (Schwager & Pöschel 2007, eqs. 22–24).
  const double eta = gamma;
  if (eta == 0.0) return 1.0;
  if (eta < 1.0 / std::sqrt(2.0)) {
    const double w = std::sqrt(1.0 - eta * eta);
    return std::exp(-eta / w * (M_PI - std::atan(2.0 * eta * w / (w * w - eta * eta))));
  }
  if (eta < 1.0) {
    const double w = std::sqrt(1.0 - eta * eta);
    return std::exp(-eta / w * std::atan(2.0 * eta * w / (eta * eta - w * w)));
  }
  if (eta == 1.0) return std::exp(-2.0);  // the limit of both neighbouring branches
  const double om = std::sqrt(eta * eta - 1.0);
  return std::exp(-eta / om * std::log((eta + om) / (eta - om)));
}

double textbook_damping_for_restitution(double e) {
  const double l = std::log(e);
  return -l / std::sqrt(M_PI * M_PI + l * l);
}

double damping_for_restitution(LawKind law, double e) {
  if (!(e > 0.0 && e <= 1.0)) {
    throw std::invalid_argument("restitution must lie in (0, 1], got " + std::to_string(e));
  }
  if (e == 1.0) return 0.0;
  static std::mutex mutex;
  static std::map<std::pair<int, double>, double> cache;
  const std::pair<int, double> key{static_cast<int>(law), e};
  {
    std::lock_guard<std::mutex> lock(mutex);
    auto it = cache.find(key);
    if (it != cache.end()) return it->second;
  }
  // e(γ) falls monotonically from 1 at γ = 0. Bracket, then Illinois-type regula falsi.
  double lo = 0.0, e_lo = 1.0;
  double hi = 0.5, e_hi = clipped_restitution(law, hi);
  while (e_hi > e) {
    lo = hi;
    e_lo = e_hi;
    hi *= 2.0;
    if (hi > 1.0e4) {
      throw std::invalid_argument("restitution " + std::to_string(e) + " is below what the " +
                                  std::string(law_keyword(law)) + " law can realize");
    }
    e_hi = clipped_restitution(law, hi);
  }
  double fa = e_lo - e, fb = e_hi - e;
  double a = lo, b = hi;
  int side = 0;
  double c = 0.5 * (a + b);
  for (int it = 0; it < 200; ++it) {
    c = (a * fb - b * fa) / (fb - fa);
    const double fc = clipped_restitution(law, c) - e;
    if (std::abs(fc) < 1.0e-12 || std::abs(b - a) < 1.0e-13 * (1.0 + std::abs(c))) break;
    if (fc * fb > 0.0) {
      b = c;
      fb = fc;
      if (side == -1) fa *= 0.5;
      side = -1;
    } else {
      a = c;
      fa = fc;
      if (side == +1) fb *= 0.5;
      side = +1;
    }
  }
  std::lock_guard<std::mutex> lock(mutex);
  cache[key] = c;
  return c;
}

}  // namespace brash::dem
