# Benchmarks (Google Benchmark): adrc's simulator against a hand-written C
# loop of the same closed loop. Not a test; run build/.../bench/bench_sim.
add_library(adrc_bench_baseline STATIC baseline_case_study.c)
target_compile_options(adrc_bench_baseline PRIVATE -Wall -Wextra -Wpedantic -Werror)
target_link_libraries(adrc_bench_baseline PRIVATE m)

add_executable(bench_sim bench_sim.cpp)
target_link_libraries(bench_sim PRIVATE adrc::sim adrc_bench_baseline benchmark::benchmark)
target_compile_options(bench_sim PRIVATE ${ADRC_WARNINGS})

# Design layer (care, lqr, place, c2d) and the runtime core's step().
add_executable(bench_design bench_design.cpp)
target_link_libraries(bench_design PRIVATE adrc::design benchmark::benchmark)
target_compile_options(bench_design PRIVATE ${ADRC_WARNINGS})

# The adrc side of bench/peers/run (one piece of work per call, JSON out).
add_executable(peer_adrc peer_adrc.cpp)
target_link_libraries(peer_adrc PRIVATE adrc::sim adrc::studies adrc_bench_baseline)
target_compile_options(peer_adrc PRIVATE ${ADRC_WARNINGS})
target_compile_definitions(peer_adrc PRIVATE ADRC_SOURCE_DIR="${PROJECT_SOURCE_DIR}")

# `adrc sweep`: a 1,000-point sweep on one and two threads, and one point's parts.
add_executable(bench_sweep bench_sweep.cpp)
target_link_libraries(bench_sweep PRIVATE adrc::studies benchmark::benchmark)
target_compile_options(bench_sweep PRIVATE ${ADRC_WARNINGS})
target_compile_definitions(bench_sweep PRIVATE ADRC_SOURCE_DIR="${PROJECT_SOURCE_DIR}")

# `adrc robust`: the 10,000-sample Monte Carlo of the case study (b in [8, 13]),
# on two threads and on one, with and without the loop analysis.
add_executable(bench_robust bench_robust.cpp)
target_link_libraries(bench_robust PRIVATE adrc::studies benchmark::benchmark)
target_compile_options(bench_robust PRIVATE ${ADRC_WARNINGS})
target_compile_definitions(bench_robust PRIVATE ADRC_SOURCE_DIR="${PROJECT_SOURCE_DIR}")

# `adrc identify`: a FOPDT fit of 10,000 samples (bench/ident_scipy.py runs it against scipy).
add_executable(bench_ident bench_ident.cpp)
target_link_libraries(bench_ident PRIVATE adrc::ident benchmark::benchmark)
target_compile_options(bench_ident PRIVATE ${ADRC_WARNINGS})
