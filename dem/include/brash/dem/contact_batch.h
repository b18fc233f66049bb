#pragma once
// Many contacts at once: the inputs of contact_core gathered into one array per component
// (structure of arrays), so that the loop over them runs in SIMD lanes. The numbers are those of
// contact_core contact by contact (the same operations in the same order; no fused multiply-add).
//
// A caller fills a batch (push_pair or push_contact), calls pair_geometry for pair batches and
// then batch_contact_forces, and reads the results and the updated histories per contact, in the
// order it pushed them. The tags are the caller's (for instance the pair slot and the particles).
#include "brash/dem/contact_kernel.h"
#include "brash/dem/contact_law.h"
#include "brash/dem/contact_params.h"
#include "brash/dem/types.h"

namespace brash::dem {

struct ContactBatch {
  static constexpr int kCapacity = 128;  // about 40 kB: stays in the first-level cache
  int size = 0;
  // Local crushing (contact_kernel.h): set by the caller when a pair of its scene has a crushing
  // pressure; the batch then runs the crushing kernel and reads and updates `plastic`.
  bool crushing = false;
  bool full() const { return size == kCapacity; }

  int tag[kCapacity], tag_i[kCapacity], tag_j[kCapacity];
  // Geometry. For pair_geometry: normal = x_j − x_i, lever_i/lever_j = R_i/R_j, m_star/r_star =
  // the inverse masses; it replaces them by the contact's unit normal, levers, m* and R*.
  alignas(64) double nx[kCapacity], ny[kCapacity], nz[kCapacity];
  alignas(64) double overlap[kCapacity], lever_i[kCapacity], lever_j[kCapacity];
  alignas(64) double m_star[kCapacity], r_star[kCapacity];
  // Kinematics at the force time.
  alignas(64) double vix[kCapacity], viy[kCapacity], viz[kCapacity], wix[kCapacity], wiy[kCapacity],
      wiz[kCapacity];
  alignas(64) double vjx[kCapacity], vjy[kCapacity], vjz[kCapacity], wjx[kCapacity], wjy[kCapacity],
      wjz[kCapacity];
  // The half kick those include, of i relative to j at the contact point (contact_point_kick): the
  // springs advance by the drift.
  alignas(64) double kx[kCapacity], ky[kCapacity], kz[kCapacity];
  // Tangential history ξ: read, and replaced by its update.
  alignas(64) double xix[kCapacity], xiy[kCapacity], xiz[kCapacity];
  // Pair parameters.
  alignas(64) double e_star[kCapacity], g_star[kCapacity], gamma[kCapacity], friction[kCapacity],
      tds[kCapacity];
  // Results: force and torque on i, torque on j, F_n, S_n, energy dissipated over the step.
  alignas(64) double fx[kCapacity], fy[kCapacity], fz[kCapacity];
  alignas(64) double tix[kCapacity], tiy[kCapacity], tiz[kCapacity], tjx[kCapacity], tjy[kCapacity],
      tjz[kCapacity];
  alignas(64) double fn[kCapacity], sn[kCapacity], dissipated[kCapacity];
  // Crushing: the plastic overlap δ_p (read, and replaced by its update), p_c, the cap's area (0:
  // the contact's), the crushing work.
  alignas(64) double plastic[kCapacity], crush[kCapacity], crush_area[kCapacity], crushed[kCapacity];

  // A pair of spheres: centres, radii, inverse masses (pair_geometry completes the geometry);
  // `face_area` the crushing cap's face (read only with crushing).
  void push_pair(int t, int i, int j, const Vec3& xi_pos, const Vec3& xj_pos, double r_i, double r_j,
                 double inv_m_i, double inv_m_j, const Vec3& v_i, const Vec3& w_i, const Vec3& v_j,
                 const Vec3& w_j, const Vec3& history, const PairParams& p, double plastic_overlap = 0.0,
                 double face_area = 0.0, const Vec3& kick = Vec3::Zero()) {
    const int c = size++;
    tag[c] = t, tag_i[c] = i, tag_j[c] = j;
    const Vec3 d = xj_pos - xi_pos;
    nx[c] = d.x(), ny[c] = d.y(), nz[c] = d.z();
    lever_i[c] = r_i, lever_j[c] = r_j, m_star[c] = inv_m_i, r_star[c] = inv_m_j;
    set_rest(c, v_i, w_i, v_j, w_j, history, p, plastic_overlap, face_area, kick);
  }
  // A contact whose geometry and effective body are known (a wall: lever_j = 0, j at rest).
  void push_contact(int t, int i, int j, const ContactGeometry& g, const ContactBody& b, const Vec3& v_i,
                    const Vec3& w_i, const Vec3& v_j, const Vec3& w_j, const Vec3& history,
                    const PairParams& p, double plastic_overlap = 0.0, const Vec3& kick = Vec3::Zero()) {
    const int c = size++;
    tag[c] = t, tag_i[c] = i, tag_j[c] = j;
    nx[c] = g.normal.x(), ny[c] = g.normal.y(), nz[c] = g.normal.z();
    overlap[c] = g.overlap, lever_i[c] = g.lever_i, lever_j[c] = g.lever_j;
    m_star[c] = b.m_star, r_star[c] = b.r_star;
    set_rest(c, v_i, w_i, v_j, w_j, history, p, plastic_overlap, b.face_area, kick);
  }

  Vec3 normal(int c) const { return Vec3(nx[c], ny[c], nz[c]); }
  Vec3 history(int c) const { return Vec3(xix[c], xiy[c], xiz[c]); }
  Vec3 w_i(int c) const { return Vec3(wix[c], wiy[c], wiz[c]); }
  Vec3 w_j(int c) const { return Vec3(wjx[c], wjy[c], wjz[c]); }
  // Contact c's result as contact_core leaves it (elastic energy not formed).
  ContactResult result(int c) const {
    ContactResult r;
    r.force_i = Vec3(fx[c], fy[c], fz[c]);
    r.torque_i = Vec3(tix[c], tiy[c], tiz[c]);
    r.torque_j = Vec3(tjx[c], tjy[c], tjz[c]);
    r.normal_force = fn[c];
    r.dissipated = dissipated[c];
    r.crushed = crushing ? crushed[c] : 0.0;
    return r;
  }

 private:
  void set_rest(int c, const Vec3& v_i, const Vec3& w_i, const Vec3& v_j, const Vec3& w_j, const Vec3& h,
                const PairParams& p, double plastic_overlap, double face_area, const Vec3& k) {
    vix[c] = v_i.x(), viy[c] = v_i.y(), viz[c] = v_i.z();
    wix[c] = w_i.x(), wiy[c] = w_i.y(), wiz[c] = w_i.z();
    vjx[c] = v_j.x(), vjy[c] = v_j.y(), vjz[c] = v_j.z();
    wjx[c] = w_j.x(), wjy[c] = w_j.y(), wjz[c] = w_j.z();
    kx[c] = k.x(), ky[c] = k.y(), kz[c] = k.z();
    xix[c] = h.x(), xiy[c] = h.y(), xiz[c] = h.z();
    e_star[c] = p.e_star, g_star[c] = p.g_star, gamma[c] = p.gamma, friction[c] = p.friction;
    tds[c] = p.tangential_damping_scale;
    plastic[c] = plastic_overlap, crush[c] = p.crush_pressure, crush_area[c] = p.crush_face ? face_area : 0.0;
  }
};

// Pair batches: from centres, radii and inverse masses to normal, overlap, levers, m* and R*, as
// the pair loop forms them (n = d/|d|, δ = R_i + R_j − |d|, ℓ = R − δ/2, m* = 1/(1/m_i + 1/m_j)).
void pair_geometry(ContactBatch& b);
// contact_core for every contact of the batch, one entry point per law (laws/law_list.h).
#define BRASH_LAW_BATCH_DECLARATION(Type, kind) \
  void batch_contact_forces(const Type& law, ContactBatch& b, double dt);
BRASH_CONTACT_LAWS(BRASH_LAW_BATCH_DECLARATION, )
#undef BRASH_LAW_BATCH_DECLARATION

}  // namespace brash::dem
