// The plant concept of the simulator: a small struct of parameters with a
// derivative f(t, x, u, d) and an output map, no class hierarchy.
//
//   struct MyPlant {
//     static constexpr unsigned N = ...;   // continuous states
//     static constexpr unsigned NU = ...;  // inputs the controller commands
//     static constexpr unsigned NY = ...;  // measured outputs y = h(x)
//     static constexpr unsigned ND = ...;  // disturbance inputs d(t)
//     static constexpr unsigned NM = ...;  // measured state for the G term (eq. 23), <= N
//     // dx = f(t, x, u, d)
//     void operator()(double t, const double (&x)[N], const double (&u)[NU],
//                     const double (&d)[ND], double (&dx)[N]) const;
//     void output(const double (&x)[N], double (&y)[NY]) const;
//     void measured_state(const double (&x)[N], double (&xm)[NM]) const;
//   };
//
// Plants are regulated to zero (the paper's v = 0): y and the measured state
// are the errors the controller sees.
#pragma once

#include <type_traits>

namespace adrc::sim {

template <class P, class = void>
struct is_plant : std::false_type {};

template <class P>
struct is_plant<P, std::void_t<decltype(P::N), decltype(P::NU), decltype(P::NY), decltype(P::ND),
                               decltype(P::NM)>> : std::true_type {};

template <class P>
inline constexpr bool is_plant_v = is_plant<P>::value;

}  // namespace adrc::sim
