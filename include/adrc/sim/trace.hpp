// The recorded time series of a run, decimated (SimOptions::record_every),
// and the recorder the simulator calls at the grid points.
#pragma once

#include <cstddef>
#include <vector>

namespace adrc::sim {

// Row k of a matrix field holds the values at t[k]; x, y, ehat, u, d are
// row-major with nx, ny, ne, nu, nd columns.
struct Trace {
  std::size_t nx = 0, ny = 0, ne = 0, nu = 0, nd = 0;
  std::vector<double> t;
  std::vector<double> x;     // plant state (the state error e of eq. 2 for the paper's plants)
  std::vector<double> y;     // true output
  std::vector<double> v;     // the reference, ny columns; empty under regulation (v = 0)
  std::vector<double> ehat;  // ESO estimate, all n + q states
  std::vector<double> u;     // applied (saturated) input
  std::vector<double> d;     // disturbance
  std::vector<unsigned char> saturated;

  std::size_t size() const { return t.size(); }
  double x_at(std::size_t k, std::size_t i) const { return x[k * nx + i]; }
  double y_at(std::size_t k, std::size_t i) const { return y[k * ny + i]; }
  double v_at(std::size_t k, std::size_t i) const { return v.empty() ? 0.0 : v[k * ny + i]; }
  double ehat_at(std::size_t k, std::size_t i) const { return ehat[k * ne + i]; }
  double u_at(std::size_t k, std::size_t i) const { return u[k * nu + i]; }
  double d_at(std::size_t k, std::size_t i) const { return d[k * nd + i]; }
};

// Appends one row: n_* values from each array.
inline void record(Trace& tr, double t, const double* x, const double* y, const double* ehat, const double* u,
                   const double* d, bool saturated) {
  tr.t.push_back(t);
  tr.x.insert(tr.x.end(), x, x + tr.nx);
  tr.y.insert(tr.y.end(), y, y + tr.ny);
  tr.ehat.insert(tr.ehat.end(), ehat, ehat + tr.ne);
  tr.u.insert(tr.u.end(), u, u + tr.nu);
  tr.d.insert(tr.d.end(), d, d + tr.nd);
  tr.saturated.push_back(saturated ? 1 : 0);
}

}  // namespace adrc::sim
