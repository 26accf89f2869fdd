// Pinocchio on the tables and states that `pinocchio_inputs` writes: the DH table as a
// Pinocchio model (joint i placed by A_{i-1}'s fixed part, its link's inertia moved
// from DH frame i into the joint frame, the tool as an operational frame), checked
// against denavit's runtime at every state, then each algorithm timed over the cycle:
// ns per call, the median of 31 passes over the 1024 states.
//
//     benches/pinocchio/run.sh   (builds this with g++ -O3 -march=native)

#include <pinocchio/algorithm/aba-derivatives.hpp>
#include <pinocchio/algorithm/aba.hpp>
#include <pinocchio/algorithm/crba.hpp>
#include <pinocchio/algorithm/frames.hpp>
#include <pinocchio/algorithm/jacobian.hpp>
#include <pinocchio/algorithm/kinematics.hpp>
#include <pinocchio/algorithm/regressor.hpp>
#include <pinocchio/algorithm/rnea-derivatives.hpp>
#include <pinocchio/algorithm/rnea.hpp>
#include <pinocchio/multibody.hpp>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <iostream>
#include <string>
#include <vector>

namespace pin = pinocchio;
using Eigen::Matrix3d;
using Eigen::Matrix4d;
using Eigen::MatrixXd;
using Eigen::Vector3d;
using Eigen::VectorXd;

struct Row {
  bool revolute;
  double theta, d, a, alpha, mass;
  Vector3d com;
  Matrix3d inertia;
};

struct State {
  VectorXd q, qd, qdd, tau, tau_id, cqd, qdd_fd;
  Matrix4d k;
  MatrixXd j, d, dtau_dq, dtau_dqd, dqdd_dq, dqdd_dqd, minv;
};

static pin::SE3 rows_se3(std::istream& in) {
  Matrix4d m;
  for (int r = 0; r < 4; ++r)
    for (int c = 0; c < 4; ++c) in >> m(r, c);
  return pin::SE3(m.topLeftCorner<3, 3>(), m.topRightCorner<3, 1>());
}

static pin::SE3 rot_z(double t) { return pin::SE3(Eigen::AngleAxisd(t, Vector3d::UnitZ()).toRotationMatrix(), Vector3d::Zero()); }
static pin::SE3 rot_x(double t) { return pin::SE3(Eigen::AngleAxisd(t, Vector3d::UnitX()).toRotationMatrix(), Vector3d::Zero()); }
static pin::SE3 shift(double x, double z) { return pin::SE3(Matrix3d::Identity(), Vector3d(x, 0, z)); }

static VectorXd read_vector(std::istream& in, int n) {
  VectorXd v(n);
  for (int i = 0; i < n; ++i) in >> v[i];
  return v;
}

static MatrixXd read_columns(std::istream& in, int r, int c) {
  MatrixXd m(r, c);
  for (int j = 0; j < c; ++j)
    for (int i = 0; i < r; ++i) in >> m(i, j);
  return m;
}

// Standard DH, A_i = Rz(θ_i) Tz(d_i) Tx(a_i) Rx(α_i): joint i sits at the fixed part of
// A_{i-1} (the base for i = 1) followed by Rz(θ_i) (and Tz(d_i) at a prismatic joint);
// after it, X_i = Tz(d_i) Tx(a_i) Rx(α_i) (Tx(a_i) Rx(α_i) at a prismatic joint) leads
// to DH frame i, where the table gives the link's inertia.
static pin::Model build(std::istream& in, int& tool) {
  std::string word;
  int n = 0;
  Vector3d g;
  in >> word >> n >> word >> g[0] >> g[1] >> g[2];
  in >> word;
  pin::SE3 previous = rows_se3(in);
  in >> word;
  pin::SE3 tool_frame = rows_se3(in);
  pin::Model model;
  model.gravity.linear(g);
  pin::JointIndex parent = 0;
  for (int i = 0; i < n; ++i) {
    Row r;
    std::string kind;
    double ixx, iyy, izz, ixy, ixz, iyz;
    in >> word >> kind >> r.theta >> r.d >> r.a >> r.alpha >> r.mass >> r.com[0] >> r.com[1] >> r.com[2] >> ixx >> iyy >> izz >> ixy >> ixz >> iyz;
    r.revolute = kind == "R";
    r.inertia << ixx, ixy, ixz, ixy, iyy, iyz, ixz, iyz, izz;
    pin::SE3 placement = previous * rot_z(r.theta) * (r.revolute ? pin::SE3::Identity() : shift(0, r.d));
    std::string name = "joint" + std::to_string(i + 1);
    parent = r.revolute ? model.addJoint(parent, pin::JointModelRZ(), placement, name)
                        : model.addJoint(parent, pin::JointModelPZ(), placement, name);
    pin::SE3 x = (r.revolute ? shift(0, r.d) : pin::SE3::Identity()) * shift(r.a, 0) * rot_x(r.alpha);
    model.appendBodyToJoint(parent, x.act(pin::Inertia(r.mass, r.com, r.inertia)), pin::SE3::Identity());
    previous = x;
  }
  tool = static_cast<int>(model.addFrame(pin::Frame("tool", parent, 0, previous * tool_frame, pin::OP_FRAME)));
  return model;
}

static std::vector<State> read_states(std::istream& in, int n) {
  std::string word;
  int count = 0;
  in >> word >> count;
  std::vector<State> xs(count);
  for (State& x : xs) {
    x.q = read_vector(in, n);
    x.qd = read_vector(in, n);
    x.qdd = read_vector(in, n);
    x.tau = read_vector(in, n);
    for (int r = 0; r < 4; ++r)
      for (int c = 0; c < 4; ++c) in >> x.k(r, c);
    x.j = read_columns(in, 6, n);
    x.d = read_columns(in, n, n);
    x.tau_id = read_vector(in, n);
    x.cqd = read_vector(in, n);
    x.qdd_fd = read_vector(in, n);
    x.dtau_dq = read_columns(in, n, n);
    x.dtau_dqd = read_columns(in, n, n);
    x.dqdd_dq = read_columns(in, n, n);
    x.dqdd_dqd = read_columns(in, n, n);
    x.minv = read_columns(in, n, n);
  }
  return xs;
}

// max |a − b| / (1 + max |b|).
static double apart(const MatrixXd& a, const MatrixXd& b) { return (a - b).cwiseAbs().maxCoeff() / (1.0 + b.cwiseAbs().maxCoeff()); }

// The model's standard parameters π, Pinocchio's order, joint 1 first.
static VectorXd parameters(const pin::Model& model) {
  VectorXd pi(10 * (model.njoints - 1));
  for (int i = 1; i < model.njoints; ++i) pi.segment<10>(10 * (i - 1)) = model.inertias[i].toDynamicParameters();
  return pi;
}

static bool check(const pin::Model& model, pin::Data& data, int tool, const std::vector<State>& xs) {
  const int n = model.nv;
  double worst = 0;
  for (const State& x : xs) {
    pin::forwardKinematics(model, data, x.q);
    pin::updateFramePlacement(model, data, tool);
    worst = std::max(worst, apart(data.oMf[tool].toHomogeneousMatrix(), x.k));
    MatrixXd j = MatrixXd::Zero(6, n);
    pin::computeFrameJacobian(model, data, x.q, tool, pin::LOCAL_WORLD_ALIGNED, j);
    worst = std::max(worst, apart(j, x.j));
    pin::crba(model, data, x.q);
    MatrixXd d = data.M.selfadjointView<Eigen::Upper>();
    worst = std::max(worst, apart(d, x.d));
    worst = std::max(worst, apart(pin::rnea(model, data, x.q, x.qd, x.qdd), x.tau_id));
    pin::computeCoriolisMatrix(model, data, x.q, x.qd);
    worst = std::max(worst, apart(data.C * x.qd, x.cqd));
    worst = std::max(worst, apart(pin::aba(model, data, x.q, x.qd, x.tau), x.qdd_fd));
    pin::computeRNEADerivatives(model, data, x.q, x.qd, x.qdd);
    worst = std::max(worst, apart(data.dtau_dq, x.dtau_dq));
    worst = std::max(worst, apart(data.dtau_dv, x.dtau_dqd));
    pin::computeABADerivatives(model, data, x.q, x.qd, x.tau);
    MatrixXd minv = data.Minv.selfadjointView<Eigen::Upper>();
    worst = std::max(worst, apart(data.ddq_dq, x.dqdd_dq));
    worst = std::max(worst, apart(data.ddq_dv, x.dqdd_dqd));
    worst = std::max(worst, apart(minv, x.minv));
    pin::computeMinverse(model, data, x.q);
    minv = data.Minv.selfadjointView<Eigen::Upper>();
    worst = std::max(worst, apart(minv, x.minv));
    // Pinocchio's regressor is of its own parameters (the link inertias in its joint
    // frames, not denavit's DH frames): Y π_pin against denavit's τ.
    pin::computeJointTorqueRegressor(model, data, x.q, x.qd, x.qdd);
    worst = std::max(worst, apart(data.jointTorqueRegressor * parameters(model), x.tau_id));
  }
  std::printf("  Pinocchio against denavit's runtime: worst %.1e (K, J, D, tau, C qd, qdd, dtau/dq, dtau/dqd, dqdd/dq, dqdd/dqd, Minv, Y pi)\n", worst);
  return worst < 1e-9;
}

// ns per call of `f` over the states: the median of 31 passes.
template <class F>
static double time_ns(const std::vector<State>& xs, F f) {
  std::vector<double> passes;
  for (int pass = 0; pass < 31; ++pass) {
    auto start = std::chrono::steady_clock::now();
    for (const State& x : xs) f(x);
    std::chrono::duration<double, std::nano> t = std::chrono::steady_clock::now() - start;
    passes.push_back(t.count() / xs.size());
  }
  std::nth_element(passes.begin(), passes.begin() + 15, passes.end());
  return passes[15];
}

int main(int argc, char** argv) {
  if (argc < 3) {
    std::fprintf(stderr, "usage: bench INPUT_DIR ROBOT...\n");
    return 2;
  }
  std::printf("| robot | function | Pinocchio (ns) |\n|---|---|---:|\n");
  for (int r = 2; r < argc; ++r) {
    std::ifstream in(std::string(argv[1]) + "/" + argv[r] + ".txt");
    if (!in) {
      std::fprintf(stderr, "%s: no inputs\n", argv[r]);
      return 2;
    }
    int tool = 0;
    pin::Model model = build(in, tool);
    pin::Data data(model);
    std::vector<State> xs = read_states(in, model.nv);
    if (!check(model, data, tool, xs)) {
      std::fprintf(stderr, "%s: the Pinocchio model disagrees with denavit's; no timings\n", argv[r]);
      return 1;
    }
    MatrixXd j = MatrixXd::Zero(6, model.nv);
    double sink = 0;
    auto row = [&](const char* function, double ns) { std::printf("| %s | %s | %.1f |\n", argv[r], function, ns); };
    row("fk", time_ns(xs, [&](const State& x) {
          pin::forwardKinematics(model, data, x.q);
          sink += pin::updateFramePlacement(model, data, tool).translation()[0];
        }));
    row("jacobian", time_ns(xs, [&](const State& x) {
          pin::computeFrameJacobian(model, data, x.q, tool, pin::LOCAL_WORLD_ALIGNED, j);
          sink += j(0, 0);
        }));
    row("mass_matrix", time_ns(xs, [&](const State& x) { sink += pin::crba(model, data, x.q)(0, 0); }));
    row("gravity", time_ns(xs, [&](const State& x) { sink += pin::computeGeneralizedGravity(model, data, x.q)[0]; }));
    row("inverse_dynamics", time_ns(xs, [&](const State& x) { sink += pin::rnea(model, data, x.q, x.qd, x.qdd)[0]; }));
    row("coriolis", time_ns(xs, [&](const State& x) { sink += pin::computeCoriolisMatrix(model, data, x.q, x.qd)(0, 0); }));
    row("forward_dynamics", time_ns(xs, [&](const State& x) { sink += pin::aba(model, data, x.q, x.qd, x.tau)[0]; }));
    row("inverse_dynamics_derivatives", time_ns(xs, [&](const State& x) {
          pin::computeRNEADerivatives(model, data, x.q, x.qd, x.qdd);
          sink += data.dtau_dq(0, 0) + data.dtau_dv(0, 0);
        }));
    row("mass_matrix_inverse", time_ns(xs, [&](const State& x) { sink += pin::computeMinverse(model, data, x.q)(0, 0); }));
    row("forward_dynamics_derivatives", time_ns(xs, [&](const State& x) {
          pin::computeABADerivatives(model, data, x.q, x.qd, x.tau);
          sink += data.ddq_dq(0, 0) + data.ddq_dv(0, 0) + data.Minv(0, 0);
        }));
    row("regressor", time_ns(xs, [&](const State& x) {
          sink += pin::computeJointTorqueRegressor(model, data, x.q, x.qd, x.qdd)(0, 0);
        }));
    if (std::isnan(sink)) std::printf("(nan)\n");
  }
  return 0;
}
