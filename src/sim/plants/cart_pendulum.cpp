// An inverted pendulum on a cart: fourth order, one input, two outputs.
// Cart position p, pendulum angle phi from upright, force F on the cart:
//
//   (M + m) p'' + m l cos(phi) phi'' - m l sin(phi) phi'^2 = F - b p' + d
//   (I + m l^2) phi'' + m l cos(phi) p'' - m g l sin(phi) = -c phi'
//
// solved for p'' and phi'' with the mass matrix's determinant
// Delta = (M + m)(I + m l^2) - (m l cos phi)^2 > 0. State [p, p', phi, phi'],
// y = [p, phi], d: a force on the cart. The analytic design model is the
// linearization at the upright rest (phi = 0), Delta0 = (M + m)(I + m l^2) - (m l)^2:
//
//   p''   = [(I + m l^2)(F - b p') - m l (m g l phi - c phi')] / Delta0
//   phi'' = [(M + m)(m g l phi - c phi') - m l (F - b p')] / Delta0
//
// with B_f on the input's channels (p'' and phi'').
#include <cmath>
#include <limits>

#include "adrc/sim/declare_plant.hpp"

namespace {

using adrc::sim::ParameterValues;

struct CartPendulum {
  static constexpr unsigned N = 4, NU = 1, NY = 2, ND = 1, NM = 4;
  double M, m, l, I, b, c, g;

  void operator()(double /*t*/, const double (&x)[4], const double (&u)[1], const double (&d)[1],
                  double (&dx)[4]) const {
    const double s = std::sin(x[2]), co = std::cos(x[2]);
    const double ml = m * l, Jp = I + m * l * l;
    const double r1 = u[0] - b * x[1] + ml * s * x[3] * x[3] + d[0];  // cart row
    const double r2 = m * g * l * s - c * x[3];                       // pendulum row
    const double det = (M + m) * Jp - ml * co * ml * co;
    dx[0] = x[1];
    dx[1] = (Jp * r1 - ml * co * r2) / det;
    dx[2] = x[3];
    dx[3] = ((M + m) * r2 - ml * co * r1) / det;
  }
  void output(const double (&x)[4], double (&y)[2]) const {
    y[0] = x[0];
    y[1] = x[2];
  }
  void measured_state(const double (&x)[4], double (&xm)[4]) const {
    for (unsigned i = 0; i < 4; ++i) xm[i] = x[i];
  }
};

CartPendulum make(const ParameterValues& v) { return {v["M"], v["m"], v["l"], v["I"], v["b"], v["c"], v["g"]}; }

}  // namespace

ADRC_REGISTER_PLANT(cart_pendulum) {
  using namespace adrc::sim;
  const double inf = std::numeric_limits<double>::infinity();
  PlantInfo info;
  info.name = "cart_pendulum";
  info.description = "Inverted pendulum on a cart (4 states, force input, cart position and angle measured)";
  info.reference = "the cart-pole of Ogata, Modern Control Engineering, with viscous cart and pivot friction";
  info.parameters = {
      {"M", "kg", "cart mass", 0.5, 0, inf, true},
      {"m", "kg", "pendulum mass", 0.2, 0, inf, true},
      {"l", "m", "pivot to the pendulum's centre of mass", 0.3, 0, inf, true},
      {"I", "kg m^2", "pendulum inertia about its centre of mass", 6e-3, 0, inf},
      {"b", "N s/m", "viscous friction of the cart", 0.1, 0, inf},
      {"c", "N m s/rad", "viscous friction of the pivot", 1e-3, 0, inf},
      {"g", "m/s^2", "gravity", 9.81, 0, inf},
  };
  info.states = {{"p", "m", "cart position"},
                 {"p_dot", "m/s", "cart speed"},
                 {"phi", "rad", "pendulum angle from upright"},
                 {"phi_dot", "rad/s", "pendulum rate"}};
  info.inputs = {{"F", "N", "force on the cart"}};
  info.outputs = {{"p", "m", "cart position"}, {"phi", "rad", "pendulum angle"}};
  info.disturbances = {{"F_d", "N", "disturbance force on the cart"}};
  info.measured = info.states;
  info.design_model = [](const ParameterValues& v) {
    const CartPendulum q = make(v);
    const double ml = q.m * q.l, Jp = q.I + q.m * q.l * q.l, det = (q.M + q.m) * Jp - ml * ml;
    adrc::design::PlantModel p;
    p.A = adrc::design::Matrix::Zero(4, 4);
    p.A(0, 1) = 1;
    p.A(1, 1) = -Jp * q.b / det;
    p.A(1, 2) = -ml * q.m * q.g * q.l / det;
    p.A(1, 3) = ml * q.c / det;
    p.A(2, 3) = 1;
    p.A(3, 1) = ml * q.b / det;
    p.A(3, 2) = (q.M + q.m) * q.m * q.g * q.l / det;
    p.A(3, 3) = -(q.M + q.m) * q.c / det;
    p.Bu = adrc::design::Matrix::Zero(4, 1);
    p.Bu(1, 0) = Jp / det;
    p.Bu(3, 0) = -ml / det;
    p.Bf = adrc::design::Matrix::Zero(4, 2);
    p.Bf(1, 0) = 1;
    p.Bf(3, 1) = 1;
    p.C = adrc::design::Matrix::Zero(2, 4);
    p.C(0, 0) = 1;
    p.C(1, 2) = 1;
    return p;
  };
  return declare<CartPendulum>(std::move(info), make);
}
