#include "plants/mujoco/mujoco_plant.hpp"

#include <algorithm>
#include <cmath>
#include <cstring>
#include <mutex>

#include "core/util/errors.hpp"

namespace ismc::mujoco {
namespace {

// MuJoCo's XML compiler keeps global state (the last loaded model): one load at a time.
std::mutex& load_mutex() {
  static std::mutex m;
  return m;
}

mjModel* compile(const std::string& xml) {
  const std::lock_guard<std::mutex> lock(load_mutex());
  auto vfs = std::make_unique<mjVFS>();
  mj_defaultVFS(vfs.get());
  const char* name = "ismc_plant.xml";
  if (mj_makeEmptyFileVFS(vfs.get(), name, static_cast<int>(xml.size())) != 0)
    throw RuntimeFailure("MuJoCo: cannot create the in-memory model file");
  const int i = mj_findFileVFS(vfs.get(), name);
  std::memcpy(vfs->filedata[i], xml.data(), xml.size());
  char error[1000] = "";
  mjModel* m = mj_loadXML(name, vfs.get(), error, sizeof(error));
  mj_deleteVFS(vfs.get());
  if (!m) throw RuntimeFailure(std::string("MuJoCo rejected the generated model: ") + error);
  return m;
}

int id_of(const mjModel* m, int type, const std::string& name) {
  const int id = mj_name2id(m, type, name.c_str());
  if (id < 0) throw RuntimeFailure("MuJoCo model has no '" + name + "'");
  return id;
}

// R = Rz(g) Ry(b) Rx(a) -> (a, b, g), each angle taken nearest to `previous` (no 2 pi jumps).
Vec3 euler_of(const Mat3& R, const Vec3& previous) {
  Vec3 e(std::atan2(R(2, 1), R(2, 2)), std::asin(std::clamp(-R(2, 0), -1.0, 1.0)),
         std::atan2(R(1, 0), R(0, 0)));
  for (int i : {0, 2}) e[i] += 2.0 * kPi * std::round((previous[i] - e[i]) / (2.0 * kPi));
  return e;
}

}  // namespace

MujocoPlant::MujocoPlant(const LoopScenario& s, const MjcfOptions& o)
    : closed_form_(s.plant_params()),
      frames_(leg_frames(s)),
      xml_(mjcf(s, o)),
      m_(compile(xml_)),
      substeps_(mujoco::substeps(s.simulation.step)) {
  const mjModel* m = m_.get();
  const int pj = id_of(m, mjOBJ_JOINT, "platform");
  a_.platform_qpos = m->jnt_qposadr[pj];
  a_.platform_qvel = m->jnt_dofadr[pj];
  a_.platform_body = id_of(m, mjOBJ_BODY, "platform");
  for (int i = 0; i < kLegs; ++i) {
    const std::string id = std::to_string(i + 1);
    const int h1 = id_of(m, mjOBJ_JOINT, "base_" + id + "_hinge_1");
    const int h2 = id_of(m, mjOBJ_JOINT, "base_" + id + "_hinge_2");
    const int sl = id_of(m, mjOBJ_JOINT, "leg_" + id);
    a_.hinge1_qpos[i] = m->jnt_qposadr[h1];
    a_.hinge2_qpos[i] = m->jnt_qposadr[h2];
    a_.slide_qpos[i] = m->jnt_qposadr[sl];
    a_.hinge1_qvel[i] = m->jnt_dofadr[h1];
    a_.hinge2_qvel[i] = m->jnt_dofadr[h2];
    a_.slide_qvel[i] = m->jnt_dofadr[sl];
    if (id_of(m, mjOBJ_ACTUATOR, "leg_" + id) != i)
      throw RuntimeFailure("MuJoCo model: actuators out of leg order");
  }
}

double MujocoPlant::coulomb(double v) const {
  const FrictionParams& f = closed_form_.params().friction;
  if (f.coulomb == 0.0) return 0.0;
  const double x = v / f.coulomb_velocity;
  return f.coulomb * (std::abs(x) > 19.1 ? std::copysign(1.0, x) : std::tanh(x));
}

void MujocoPlant::set_state(mjData* d, const PlantState& x) const {
  const mjModel* m = m_.get();
  mj_resetData(m, d);
  PoseKinematics k;
  closed_form_.kinematics(x.X, k);
  const Eigen::Quaterniond quat(k.R);
  double* qp = d->qpos + a_.platform_qpos;
  double* qv = d->qvel + a_.platform_qvel;
  const Vec3 v = x.Xd.head<3>();
  const Vec3 omega = k.T * x.Xd.tail<3>();
  const Vec3 omega_body = k.R.transpose() * omega;  // a free joint's angular rate is local
  for (int j = 0; j < 3; ++j) {
    qp[j] = k.p[j];
    qv[j] = v[j];
    qv[3 + j] = omega_body[j];
  }
  qp[3] = quat.w();
  qp[4] = quat.x();
  qp[5] = quat.y();
  qp[6] = quat.z();
  for (int i = 0; i < kLegs; ++i) {
    // leg direction in the base frame: d = Rx(t1) Ry(t2) z = (s2, -s1 c2, c1 c2)
    const Mat3& R0 = frames_.base_rotation[i];
    const Vec3 dl = R0.transpose() * k.n[i];
    const double t2 = std::asin(std::clamp(dl.x(), -1.0, 1.0));
    const double t1 = std::atan2(-dl.y(), dl.z());
    const Vec3 vA = v + omega.cross(k.r[i]);
    const double qd = k.n[i].dot(vA);
    const Vec3 dd = R0.transpose() * ((vA - qd * k.n[i]) / k.q[i]);  // d/dt of dl
    d->qpos[a_.hinge1_qpos[i]] = t1;
    d->qpos[a_.hinge2_qpos[i]] = t2;
    d->qpos[a_.slide_qpos[i]] = k.q[i] - frames_.home_length[i];
    d->qvel[a_.hinge1_qvel[i]] =
        (dl.y() * dd.z() - dl.z() * dd.y()) / (dl.y() * dl.y() + dl.z() * dl.z());
    d->qvel[a_.hinge2_qvel[i]] = dd.x() / std::cos(t2);
    d->qvel[a_.slide_qvel[i]] = qd;
  }
  mj_forward(m, d);
}

std::unique_ptr<PlantRun> MujocoPlant::start(const PlantState& x0) const {
  return start_mujoco(x0);
}

std::unique_ptr<MujocoRun> MujocoPlant::start_mujoco(const PlantState& x0) const {
  return std::make_unique<MujocoRun>(*this, x0);
}

MujocoRun::MujocoRun(const MujocoPlant& plant, const PlantState& x0)
    : plant_(plant), d_(mj_makeData(plant.model())), x_(x0) {
  if (!d_) throw RuntimeFailure("MuJoCo: cannot allocate mjData");
  plant_.set_state(d_.get(), x0);
  read_state();
}

void MujocoRun::read_state() {
  const auto& a = plant_.addresses();
  const double* qp = d_->qpos + a.platform_qpos;
  const double* qv = d_->qvel + a.platform_qvel;
  const Mat3 R = Eigen::Quaterniond(qp[3], qp[4], qp[5], qp[6]).normalized().toRotationMatrix();
  const Vec3 e = euler_of(R, x_.X.tail<3>());
  const Vec3 omega = R * Vec3(qv[3], qv[4], qv[5]);
  x_.X << qp[0], qp[1], qp[2], e;
  x_.Xd.head<3>() = Vec3(qv[0], qv[1], qv[2]);
  x_.Xd.tail<3>() = euler_rate_map(e).partialPivLu().solve(omega);
}

const PlantState& MujocoRun::step(const Vec6& tau, double t, double h, PoseKinematics& k,
                                  const Disturbance* disturbance) {
  const mjModel* m = plant_.model();
  mjData* d = d_.get();
  const int n = plant_.substeps();
  if (std::abs(h - n * m->opt.timestep) > 1e-12 * h)
    throw RuntimeFailure("MuJoCo plant: step " + std::to_string(h) + " s is not " +
                         std::to_string(n) + " of the model's " + std::to_string(m->opt.timestep));
  const auto& a = plant_.addresses();
  for (int i = 0; i < kLegs; ++i) d->ctrl[i] = tau[i];
  if (disturbance) {
    // w_ext is a generalised force in (p, Theta): a force on the platform's centre and the
    // torque n with T^T n = w_Theta
    const Vec6 w = (*disturbance)(t, x_);
    const Vec3 n =
        euler_rate_map(x_.X.tail<3>()).transpose().partialPivLu().solve(Vec3(w.tail<3>()));
    double* f = d->xfrc_applied + 6 * a.platform_body;
    for (int j = 0; j < 3; ++j) {
      f[j] = w[j];
      f[3 + j] = n[j];
    }
  }
  for (int j = 0; j < n; ++j) {
    for (int i = 0; i < kLegs; ++i)
      d->qfrc_applied[a.slide_qvel[i]] = -plant_.coulomb(d->qvel[a.slide_qvel[i]]);
    mj_step(m, d);
  }
  read_state();
  plant_.closed_form().kinematics(x_.X, k);
  return x_;
}

void MujocoRun::legs(const PoseKinematics&, Vec6& q, Vec6& qd) const {
  const auto& a = plant_.addresses();
  for (int i = 0; i < kLegs; ++i) {
    q[i] = plant_.frames().home_length[i] + d_->qpos[a.slide_qpos[i]];
    qd[i] = d_->qvel[a.slide_qvel[i]];
  }
}

double MujocoRun::constraint_violation() const {
  // efc_pos of an equality row is its violation; the connect rows come first (no contacts)
  double worst = 0.0;
  for (int r = 0; r < d_->nefc; ++r)
    if (d_->efc_type[r] == mjCNSTR_EQUALITY) worst = std::max(worst, std::abs(d_->efc_pos[r]));
  return worst;
}

}  // namespace ismc::mujoco
