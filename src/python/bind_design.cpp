// Bindings of the design layer (include/adrc/design/): Riccati equations, LQR,
// pole placement, controllability, c2d, the paper's plant models and the ADRC
// design. Matrices cross as Eigen <-> numpy (copies); the Python layer has
// already turned 1-D/scalar arguments into 2-D float64 arrays.
#include <pybind11/complex.h>
#include <pybind11/eigen.h>
#include <pybind11/stl.h>

#include <optional>
#include <sstream>
#include <string>

#include "adrc/design/c2d.hpp"
#include "adrc/design/care.hpp"
#include "adrc/design/ctrb.hpp"
#include "adrc/design/design.hpp"
#include "adrc/design/lqr.hpp"
#include "adrc/design/observer.hpp"
#include "adrc/design/paper_plants.hpp"
#include "adrc/design/place.hpp"
#include "bindings.hpp"

namespace adrc::python {

using design::ComplexVector;
using design::Matrix;
using design::Vector;

namespace {

py::tuple riccati_tuple(const design::RiccatiSolution& s) {
  return py::make_tuple(s.X, s.poles, s.K, s.residual);
}

py::tuple lqr_tuple(const design::LqrResult& r) { return py::make_tuple(r.K, r.P, r.poles, r.residual); }

}  // namespace

void bind_design(py::module_& m) {
  py::class_<design::PlantModel>(m, "PlantModel",
                                 "The plant model of eq. (1): x' = A x + B_u u + B_f f, y = C x "
                                 "(include/adrc/design/augment.hpp).")
      .def(py::init([](const Matrix& A, const Matrix& Bu, const Matrix& Bf, const Matrix& C, const Matrix& Cm) {
             design::PlantModel p{A, Bu, Bf, C, Cm};
             design::validate(p);
             return p;
           }),
           py::arg("A"), py::arg("Bu"), py::arg("Bf"), py::arg("C"), py::arg("Cm") = Matrix(),
           "Cm: the measured state x_m = Cm x a G term feeds back, for a plant of another order "
           "than the design model's; empty: x itself.")
      .def_property_readonly("A", [](const design::PlantModel& p) { return p.A; })
      .def_property_readonly("Bu", [](const design::PlantModel& p) { return p.Bu; })
      .def_property_readonly("Bf", [](const design::PlantModel& p) { return p.Bf; })
      .def_property_readonly("C", [](const design::PlantModel& p) { return p.C; })
      .def_property_readonly("Cm", [](const design::PlantModel& p) { return p.Cm; })
      .def_property_readonly("n", [](const design::PlantModel& p) { return p.A.rows(); })
      .def_property_readonly("m", [](const design::PlantModel& p) { return p.Bu.cols(); })
      .def_property_readonly("q", [](const design::PlantModel& p) { return p.Bf.cols(); })
      .def_property_readonly("r", [](const design::PlantModel& p) { return p.C.rows(); })
      .def("__repr__", [](const design::PlantModel& p) {
        return "PlantModel(n=" + std::to_string(p.A.rows()) + ", m=" + std::to_string(p.Bu.cols()) +
               ", q=" + std::to_string(p.Bf.cols()) + ", r=" + std::to_string(p.C.rows()) + ")";
      });


  m.def("care", [](const Matrix& A, const Matrix& B, const Matrix& Q, const Matrix& R) {
    return riccati_tuple(design::care(A, B, Q, R));
  });
  m.def("dare", [](const Matrix& A, const Matrix& B, const Matrix& Q, const Matrix& R) {
    return riccati_tuple(design::dare(A, B, Q, R));
  });
  m.def("lqr", [](const Matrix& A, const Matrix& B, const Matrix& Q, const Matrix& R) {
    return lqr_tuple(design::lqr(A, B, Q, R));
  });
  m.def("dlqr", [](const Matrix& A, const Matrix& B, const Matrix& Q, const Matrix& R) {
    return lqr_tuple(design::dlqr(A, B, Q, R));
  });
  m.def("place", &design::place);
  py::class_<design::PlaceResult>(m, "PlaceResult",
                                  "A verified pole placement and its diagnostics (include/adrc/design/place.hpp).")
      .def_readonly("K", &design::PlaceResult::K, "gain, eig(A - B K) = requested poles")
      .def_readonly("poles", &design::PlaceResult::poles, "achieved eig(A - B K), paired with the requested poles")
      .def_readonly("pole_error", &design::PlaceResult::pole_error,
                    "max |achieved - requested| / max |requested|")
      .def_readonly("cond", &design::PlaceResult::cond, "condition number of the closed-loop eigenvectors")
      .def_readonly("method", &design::PlaceResult::method, "'knv0' or 'sb01bd' ('hessenberg', 'hessenberg_bv' in a build without SLICOT)")
      .def_readonly("iterations", &design::PlaceResult::iterations, "KNV sweeps (0 for sb01bd)")
      .def("__repr__", [](const design::PlaceResult& r) {
        std::ostringstream s;
        s.precision(3);
        s << "PlaceResult(method='" << r.method << "', pole_error=" << r.pole_error << ", cond=" << r.cond << ")";
        return s.str();
      });
  m.def("place_result", &design::place_result, py::arg("A"), py::arg("B"), py::arg("p"),
        "Pole placement with diagnostics: a PlaceResult (K, poles, pole_error, cond, method, iterations); "
        "docs/place.md.");
  m.def("acker", &design::acker);
  m.def("ctrb", &design::ctrb);
  m.def("obsv", &design::obsv);
  m.def("rank", [](const Matrix& M) { return design::rank(M); });
  m.def("c2d", [](const Matrix& A, const Matrix& B, double Ts, const std::string& method) {
    const design::Discretized d = design::c2d(A, B, Ts, option_from(scenario::kC2dMethods, "method", method));
    return py::make_tuple(d.Ad, d.Bd);
  });
  m.def("bandwidth_poles", [](double omega_o, Eigen::Index count) {
    if (count < 1) throw py::value_error("bandwidth_poles: count must be >= 1, got " + std::to_string(count));
    return design::bandwidth_poles(omega_o, count);
  });

  using D = design::Design;
  py::class_<D>(m, "Design", "A verified ADRC design (include/adrc/design/design.hpp).")
      .def_property_readonly("K", [](const D& d) { return d.lq.K; })
      .def_property_readonly("P", [](const D& d) { return d.lq.P; })
      .def_property_readonly("lq_poles", [](const D& d) { return d.lq.poles; })
      .def_property_readonly("care_residual", [](const D& d) { return d.lq.residual; })
      .def_property_readonly("L", [](const D& d) { return d.L; })
      .def_property_readonly("observer_poles", [](const D& d) { return d.observer_poles; })
      .def_property_readonly("Pi", [](const D& d) { return d.Pi; })
      .def_property_readonly("Gamma", [](const D& d) { return d.Gamma; })
      .def_property_readonly("Gamma_effective", [](const D& d) { return d.Gamma_effective; })
      .def_property_readonly("F", [](const D& d) { return d.F; })
      .def_property_readonly("G", [](const D& d) { return d.G; })
      .def_property_readonly("u_min", [](const D& d) { return d.u_min; })
      .def_property_readonly("u_max", [](const D& d) { return d.u_max; })
      .def_property_readonly("A_aug", [](const D& d) { return d.aug.A; })
      .def_property_readonly("Bu_aug", [](const D& d) { return d.aug.Bu; })
      .def_property_readonly("C_aug", [](const D& d) { return d.aug.C; })
      .def_property_readonly("Bh_aug", [](const D& d) { return d.aug.Bh; })
      .def_property_readonly("n", [](const D& d) { return d.lq.K.cols(); })
      .def_property_readonly("q", [](const D& d) { return d.aug.A.rows() - d.lq.K.cols(); })
      .def_property_readonly("m", [](const D& d) { return d.lq.K.rows(); })
      .def_property_readonly("r", [](const D& d) { return d.aug.C.rows(); })
      .def_property_readonly("closed_loop_poles", [](const D& d) { return d.continuous.poles; })
      .def_property_readonly("slowest_rate", [](const D& d) { return d.continuous.slowest_rate; })
      .def_property_readonly("Ts", [](const D& d) -> std::optional<double> {
        if (!d.eso) return std::nullopt;
        return d.eso->Ts;
      })
      .def_property_readonly("sampled_poles", [](const D& d) -> std::optional<ComplexVector> {
        if (!d.sampled) return std::nullopt;
        return d.sampled->poles;
      })
      .def_property_readonly("sampled_slowest_rate", [](const D& d) -> std::optional<double> {
        if (!d.sampled) return std::nullopt;
        return d.sampled->slowest_rate;
      })
      .def_property_readonly("spectral_radius", [](const D& d) -> std::optional<double> {
        if (!d.sampled) return std::nullopt;
        return d.sampled->spectral_radius;
      })
      .def_property_readonly("eso", [](const D& d) -> py::object {
        if (!d.eso) return py::none();
        py::dict e;
        e["form"] = std::string(scenario::option_name(scenario::kEsoForms, d.eso->form));
        e["Ts"] = d.eso->Ts;
        e["Phi"] = d.eso->Phi;
        e["Gam"] = d.eso->Gam;
        e["Lp"] = d.eso->Lp;
        e["M"] = d.eso->M;
        e["Ct"] = d.eso->Ct;
        return std::move(e);
      })
      .def_property_readonly("checks", [](const D& d) { return d.checks; })
      .def_property_readonly("warnings", [](const D& d) { return d.warnings; })
      .def("__repr__", [](const D& d) {
        std::string s = "Design(n=" + std::to_string(d.lq.K.cols()) +
                        ", q=" + std::to_string(d.aug.A.rows() - d.lq.K.cols()) +
                        ", m=" + std::to_string(d.lq.K.rows()) + ", r=" + std::to_string(d.aug.C.rows());
        s += d.eso ? ", Ts=" + std::to_string(d.eso->Ts) : std::string(", continuous");
        return s + ")";
      });

  // adrc.design fills a DesignSpec (bind_options.cpp) and passes it.
  m.def("design", &design::design, py::arg("spec"));
}

}  // namespace adrc::python
