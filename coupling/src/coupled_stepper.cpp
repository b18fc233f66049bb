#include "brash/coupling/coupled_stepper.h"

#include <chrono>
#include <cmath>
#include <limits>

namespace brash::coupling {

CoupledStepper::CoupledStepper(dem::DemSystem& dem, StructureSurface& surface, StructureContacts& contacts,
                               StructureModel& structure, int substeps)
    : dem_(dem),
      surface_(surface),
      contacts_(contacts),
      structure_(structure),
      substeps_(std::max(1, substeps)) {
  last_loads_ = Eigen::VectorXd::Zero(structure.displacement().size());
}

namespace {
using Clock = std::chrono::steady_clock;
double seconds(Clock::time_point a, Clock::time_point b) {
  return std::chrono::duration<double>(b - a).count();
}
}  // namespace

CoupledStepper::Timing CoupledStepper::timing() const {
  return Timing{step_seconds_, structure_seconds_, contacts_.seconds()};
}

void CoupledStepper::step() {
  const Clock::time_point t0 = Clock::now();
  // The surface moves with the structure's last velocity during the substeps: the forces of DEM
  // substep j (at t_s + j·Δt_d) see it where that velocity has carried it by then.
  if (surface_stale_) {
    surface_.update(structure_.displacement(), structure_.velocity(), double(substeps_) * dem_.dt());
    surface_stale_ = false;
    structure_seconds_ += seconds(t0, Clock::now());
  }
  surface_.advance_to(double(count_ + 1) * dem_.dt());
  dem_.step();
  Clock::time_point t2 = Clock::now();
  if (++count_ == substeps_) {
    const double dts = double(substeps_) * dem_.dt();
    contacts_.take_nodal_impulse(last_loads_);
    last_loads_ /= dts;
    structure_.advance(last_loads_);
    count_ = 0;
    ++structure_steps_;
    surface_stale_ = true;
    const Clock::time_point t3 = Clock::now();
    structure_seconds_ += seconds(t2, t3);
    t2 = t3;
  }
  step_seconds_ += seconds(t0, t2);
}

Eigen::VectorXd modal_nodal_mass(const fem::ShellModel& model, const fem::Modes& modes) {
  const Eigen::Index n_nodes = Eigen::Index(model.mesh().nodes.size());
  Eigen::MatrixXd compliance = Eigen::MatrixXd::Zero(3, n_nodes);  // Σ_i φ_i(n, d)², d = x, y, z
  for (Eigen::Index i = 0; i < modes.shapes.cols(); ++i) {
    const Eigen::VectorXd phi = model.expand_to_full(modes.shapes.col(i));
    for (Eigen::Index n = 0; n < n_nodes; ++n) compliance.col(n) += phi.segment<3>(6 * n).cwiseAbs2();
  }
  Eigen::VectorXd mass(n_nodes);
  for (Eigen::Index n = 0; n < n_nodes; ++n) {
    const double c = compliance.col(n).maxCoeff();
    mass(n) = c > 0.0 ? 1.0 / c : std::numeric_limits<double>::infinity();
  }
  return mass;
}

double coupling_step_limit(const Eigen::VectorXd& nodal_mass, const dem::ParticleStore& P,
                           const dem::PairTable& pairs, const dem::ContactSettings& contact, int material,
                           double v, int min_steps_per_contact) {
  double m_node = std::numeric_limits<double>::infinity();
  for (int k = 0; k < nodal_mass.size(); ++k)
    if (nodal_mass(k) > 0.0) m_node = std::min(m_node, nodal_mass(k));
  // Per particle, the contact spring k_c and dashpot c = 2γ√(k_c·m_p) acting on the lightest node:
  // the node oscillator is stable (explicit, lowered for damping as docs/design/PHYSICS.md §1.4 does) for
  // Δt ≤ (1/ω)(√(1 + ζ²) − ζ) with ω = √(k_c/m_node), ζ = γ·√(m_p/m_node) (docs/physics-choices.md §30).
  double limit = std::numeric_limits<double>::infinity();
  const dem::ContactLaw law = dem::make_contact_law(contact);
  for (std::size_t i = 0; i < P.size(); ++i) {
    if (P.inv_mass[i] == 0.0) continue;
    const double m_p = 1.0 / P.inv_mass[i];
    const dem::PairParams& pp = pairs(P.material[i], material);
    const double k_c = dem::spring_at_impact(law, pp, m_p, P.radius[i], v).normal_stiffness;
    if (!(k_c > 0.0)) continue;
    const double zeta = pp.gamma * std::sqrt(m_p / m_node);
    limit = std::min(limit, std::sqrt(m_node / k_c) * (std::sqrt(1.0 + zeta * zeta) - zeta));
    // Accuracy: the structure step resolves the contact (half period π√(m_p/k_c) on a fixed wall).
    if (min_steps_per_contact > 0)
      limit = std::min(limit, M_PI * std::sqrt(m_p / k_c) / double(min_steps_per_contact));
  }
  return limit;
}

}  // namespace brash::coupling

namespace brash::coupling {

void CoupledStepper::archive_state(dem::StateArchive& ar) {
  ar.value("coupling/substep_count", count_);
  ar.value("coupling/structure_steps", structure_steps_);
  ar.array("coupling/last_loads", last_loads_);
  std::vector<Eigen::VectorXd*> s = structure_.state();
  for (std::size_t k = 0; k < s.size(); ++k) ar.array("structure/state_" + std::to_string(k), *s[k]);
  contacts_.archive_state(ar);
  if (ar.loading()) surface_stale_ = true;
}

}  // namespace brash::coupling
