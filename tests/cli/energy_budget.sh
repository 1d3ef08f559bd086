#!/usr/bin/env bash
# The energy budget of timeseries.csv (docs/method.md §1.13): energy_balance = E_k + E_p + U -
# W_fs (fluids and bodies, W_fs the work of the fluid-solid forces).
#  1. Inviscid (alpha = 0) the semi-discrete system keeps energy_balance exactly (the pressure term
#     of paper eq. 3 and the continuity equation exchange E_k and U pairwise, the wall forces are in
#     W_fs), so its drift is time-integration error: below 1e-3 of the kinetic energy at cfl 1/32,
#     and at least 8 times smaller than at cfl 1/8 (the Verlet scheme is second order: 16 times).
#     Dam break (tank walls) and a plate falling into water (a moving body), both unsettled, 0.01 s
#     and 0.03 s, dp = 0.02.
#  2. With the default viscosity (alpha = 0.5) the viscous term only dissipates: at cfl 1/8 the
#     balance never rises between rows by more than 1e-3 of the kinetic energy, and has fallen by the
#     end of a 0.2 s dam break.
set -u
slamsph=$1 cases=$2 work=$3
rm -rf "$work" && mkdir -p "$work"
failures=0
fail() { echo "FAIL $1"; failures=$((failures + 1)); }
dam=(--set resolution.dp=0.02 --set water.gate=false --set time.settle=0 --set output.snapshot_interval=0
     --set output.interval=0.001)
plate=(--set resolution.dp=0.02 --set air.enabled=false --set time.settle=0
       --set plate.drop_height=0.01 --set time.end=0.03 --set output.snapshot_interval=0
       --set output.interval=0.002)
for cfl in 0.125 0.03125; do
  "$slamsph" run "$cases/dam_break.toml" --out "$work/dam_$cfl" --quiet --threads 2 "${dam[@]}" \
    --set time.end=0.01 --set physics.alpha=0 --set time.cfl=$cfl || fail "dam break cfl $cfl"
  "$slamsph" run "$cases/plate_drop.toml" --out "$work/plate_$cfl" --quiet --threads 2 \
    "${plate[@]}" --set physics.alpha=0 --set time.cfl=$cfl || fail "plate cfl $cfl"
done
"$slamsph" run "$cases/dam_break.toml" --out "$work/viscous" --quiet --threads 2 "${dam[@]}" \
  --set time.end=0.2 --set time.cfl=0.125 || fail "viscous dam break"

/usr/bin/python3 - "$work" <<'PY' || fail "energy budget"
import csv, sys
work = sys.argv[1]

def read(name):
    with open(f"{work}/{name}/timeseries.csv", newline="") as f:
        rows = list(csv.reader(f))
    header = [h.split(" ")[0] for h in rows[0]]
    return {k: [float(r[i]) for r in rows[1:]] for i, k in enumerate(header)}

def kinetic(d):
    return [a + b + c for a, b, c in zip(d["ke_water"], d["ke_air"], d["ke_plate"])]

ok = True
for case in ("dam", "plate"):
    coarse, fine = read(f"{case}_0.125"), read(f"{case}_0.03125")
    drift_coarse = max(abs(e - coarse["energy_balance"][0]) for e in coarse["energy_balance"])
    drift_fine = max(abs(e - fine["energy_balance"][0]) for e in fine["energy_balance"])
    scale = max(kinetic(fine))
    work_done = max(abs(w) for w in fine["boundary_work"])
    print(f"{case}: max KE {scale:.4g} J/m, |W_fs| up to {work_done:.4g} J/m, balance drift "
          f"{drift_coarse:.3g} (cfl 1/8) and {drift_fine:.3g} J/m (cfl 1/32)")
    if not drift_fine < 1e-3 * scale:
        print(f"FAIL {case}: drift {drift_fine} not below 1e-3 of the kinetic energy {scale}"); ok = False
    if not drift_coarse > 8 * drift_fine:
        print(f"FAIL {case}: drift falls only {drift_coarse / drift_fine:.3g} times for 4 times dt"); ok = False
    if not work_done > 10 * drift_coarse:
        print(f"FAIL {case}: the walls do too little work for the check to test W_fs"); ok = False

viscous = read("viscous")
balance, ke = viscous["energy_balance"], kinetic(viscous)
rises = [(viscous["t"][i], balance[i] - balance[i - 1]) for i in range(1, len(balance))
         if balance[i] - balance[i - 1] > 1e-3 * max(ke[i], ke[i - 1])]
print(f"viscous: balance {balance[0]:.6g} -> {balance[-1]:.6g} J/m, max KE {max(ke):.4g} J/m")
if rises:
    print(f"FAIL viscous: the balance rises at {rises[:3]}"); ok = False
if not balance[-1] < balance[0]:
    print("FAIL viscous: no dissipation"); ok = False
sys.exit(0 if ok else 1)
PY
[ "$failures" -eq 0 ] && echo "energy budget: all checks passed"
exit "$failures"
