#!/usr/bin/env bash
# Runs the paper's studies (configs/paper/sweeps/*.toml) and draws figures/*.png.
# Resumable: finished cases are skipped on a second call.
#   SWEEPS="fig2 fig3"   run only these sweeps (default: the paper's, 16k first; the
#                        stick-slip map, about 2.6 h (2.0 h with SWEEP_JOBS=2), only when
#                        named: SWEEPS=stick-slip-map; the friction law, about 4 h with
#                        SWEEP_JOBS=2, likewise: SWEEPS=friction-law; the lubricity and
#                        contact studies, about 2.3 h and 1 h: SWEEPS=lubricity, SWEEPS=contact)
#   RESULTS=dir          where the sweeps go (default results/reproduce)
#   SWEEP_JOBS=N         cases run at once by each sweep (default 1; they share the cores)
set -euo pipefail
cd "$(dirname "$0")/.."
BIN=${BIN:-build/tribosph}
RESULTS=${RESULTS:-results/reproduce}
SWEEP_JOBS=${SWEEP_JOBS:-1}
SWEEPS=${SWEEPS:-"fig2 fig3 fig4-16k fig5-16k dt-convergence choices fig4-432k fig5-432k"}
mkdir -p "$RESULTS"
start=$(date +%s)
for s in $SWEEPS; do
  echo "== sweep $s" >&2
  status=0
  "$BIN" sweep "configs/paper/sweeps/$s.toml" --out "$RESULTS/$s" --jobs "$SWEEP_JOBS" || status=$?
  # 3: some case went unstable (expected for large dt); anything else is an error
  if [ "$status" -ne 0 ] && [ "$status" -ne 3 ]; then
    echo "reproduce: sweep $s failed with status $status" >&2
    exit "$status"
  fi
done
/usr/bin/python3 scripts/plot_figures.py "$RESULTS" --out figures
if [ -f "$RESULTS/friction-law/sweep.csv" ]; then
  /usr/bin/python3 scripts/plot_friction_law.py "$RESULTS/friction-law" --out figures/friction_law.png
fi
if [ -f "$RESULTS/lubricity/sweep.csv" ]; then
  /usr/bin/python3 scripts/plot_lubricity.py "$RESULTS/lubricity" --out figures/lubricity.png
fi
if [ -f "$RESULTS/contact/sweep.csv" ]; then
  /usr/bin/python3 scripts/plot_contact.py "$RESULTS/contact" --out figures/contact_area.png
fi
echo "reproduce: done in $(( $(date +%s) - start )) s" >&2
