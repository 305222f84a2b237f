#!/bin/sh
# Regenerates the sweeps, fronts and figures of docs/choosing_gamma.md:
#   sh docs/choosing_gamma.sh [BUILD_DIR]      (default build/release)
# from the repository's root. Writes docs/img/choosing_gamma/*.png and the
# result tables into choosing-gamma/ (not committed). About two minutes on 2 cores.
set -eu
ADRC=${1:-build/release}/adrc
OUT=choosing-gamma
IMG=docs/img/choosing_gamma
mkdir -p "$OUT" "$IMG"

# The paper's scenarios with the observer parametrized by its bandwidth
# (all n + q poles at -omega_o), so that omega_o can be swept; the case
# study's paper design is omega_o = 400, the IWP's L = [60, 1100, 6000] is not
# a bandwidth design (poles -10, -20, -30 on a chain), so its sweep brackets it.
sed 's/^poles = \[-400.0, -400.0, -400.0\]/bandwidth = 400.0/' scenarios/paper_case_study.toml > "$OUT/case_study.toml"
sed 's/^L = \[\[60.0\], \[1100.0\], \[6000.0\]\]/bandwidth = 20.0/' scenarios/examples/paper_iwp_pulse_0p1s.toml > "$OUT/iwp.toml"
grep -q '^bandwidth = 400.0' "$OUT/case_study.toml"
grep -q '^bandwidth = 20.0' "$OUT/iwp.toml"

# Case study: Gamma_22 (the entry that acts, eq. 18) x omega_o, case diag(1,10), both disturbances.
"$ADRC" sweep "$OUT/case_study.toml" --case "diag(1,10)" \
  --vary 'compensator.Gamma[diag(1,10)].value[1][1]=0,1,2,5,10,20,50,100,200,500,1000' \
  --vary 'observer.bandwidth=100..2000:14:log' --csv "$OUT/case_study.csv" -q
# IWP: Gamma_22 of the [1, gamma] case x omega_o, sampled at Ts = 1 ms, the paper's pulse.
"$ADRC" sweep "$OUT/iwp.toml" --case "[1,20]" \
  --vary 'compensator.Gamma["[1,20]"].value[1][1]=1,2,5,10,20,50,100,200,500,1000,2000' \
  --vary 'observer.bandwidth=5..80:13:log' --csv "$OUT/iwp.csv" -q

front() {  # front NAME TABLE OBJECTIVES WHERE
  "$ADRC" pareto "$OUT/$2.csv" --minimize "$3" --where "$4" --json > "$OUT/$1.json"
  "$ADRC" pareto "$OUT/$2.csv" --minimize "$3" --where "$4" --out "$IMG/$1.png" > "$OUT/$1.txt"
}
front cs_iae_noise case_study iae,noise_to_u "disturbance == sin"
front cs_iae_disk case_study iae,max:disk_margin "disturbance == sin"
front cs_iae_peak_u case_study iae,max_abs_u "disturbance == pulse"
front cs_iae_u2 case_study iae,int_u2 "disturbance == pulse"
front iwp_iae_noise iwp iae,noise_to_u "stable == 1"
front iwp_iae_disk iwp iae,max:disk_margin "stable == 1"
front iwp_iae_peak_u iwp iae,max_abs_u "stable == 1"
front iwp_iae_u2 iwp iae,int_u2 "stable == 1"

# Robustness (docs/robustness.md): each case's controller on 1000 sampled
# plants; the IAE's empirical CDFs and scatters against the most influential parameter.
robust() {  # robust NAME SCENARIO DISTURBANCE
  rm -rf "$OUT/$1"
  "$ADRC" robust "scenarios/examples/$2.toml" --metrics iae --disturbance "$3" --out "$OUT/$1" -q > "$OUT/$1.txt"
  cp "$OUT/$1/iae_$3_ecdf.png" "$IMG/$1_iae_ecdf.png"
  cp "$OUT/$1/iae_$3_scatter.png" "$IMG/$1_iae_scatter.png"
}
robust cs_robust robust_case_study sin
robust iwp_robust robust_iwp pulse
echo "tables in $OUT/, figures in $IMG/"
