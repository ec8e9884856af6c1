#!/bin/sh
# The spin harness (spin.cpp) against a variant copy of the core: CORE (default /tmp/core_var),
# made from src/core and variant.patch when missing. Each argument is a set of -D switches
# (variant.patch: PLANEDEM_JOIN_MU, PLANEDEM_VW, PLANEDEM_VW_BONDS_ONLY, PLANEDEM_COMMON_N; none
# gives today's law); each is run on four pairs (ri fixed, rj spun at 100 rad/s, 0.1 s) at two
# timesteps. usage: bench/spin_energy/variants.sh "" "-DPLANEDEM_VW=15 -DPLANEDEM_JOIN_MU=-1 ..."
CORE=${CORE:-/tmp/core_var}
cd "$(dirname "$0")/../.." || exit 1
if [ ! -d "$CORE" ]; then
  cp -r src/core "$CORE" && (cd "$CORE" && patch -p1 -s < "$OLDPWD/bench/spin_energy/variant.patch") || exit 1
fi
for defs in "$@"; do
  echo "=== ${defs:-today's law}"
  nice -n 10 g++ -std=c++17 -O2 -I"$CORE" $defs bench/spin_energy/spin.cpp -o /tmp/spin_v || exit 1
  for pair in "0.01 0.01" "0.1 0.01" "0.001 0.01" "0.01 0.1"; do
    for dt in 2e-7 1e-7; do
      printf '%s dt %s: ' "$pair" "$dt"
      nice -n 10 /tmp/spin_v $pair $dt 0.1 2>&1 | tail -1
    done
  done
done
