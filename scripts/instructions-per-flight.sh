#!/usr/bin/env bash
# Instructions per flight, counted by callgrind (valgrind), which the machine's load does not
# move: each case is flown 1 and 1+K times by hpr-engine's `flight_counts` bench binary, and the
# difference divided by K is one flight with the start-up taken out. The Performance chapter
# quotes what this prints.
#
#     scripts/instructions-per-flight.sh [K] [CASE ...]
#
# With no cases it counts the chapter's: Calisto's summary flight (descent at the terminal
# velocity, the default, and integrated), its recorded flight, the main's sizes, the first rocket
# in 1 to 16 tubes, and a dispersed Monte Carlo flight; then the slopes (instructions a second of
# descent, a component, a recorded row). Needs valgrind (`apt-get install valgrind`).
set -euo pipefail
cd "$(dirname "$0")/.."
extra="${1:-10}"
shift || true
command -v valgrind >/dev/null || { echo "valgrind is not installed (apt-get install valgrind)" >&2; exit 1; }
binary=$(cargo bench -p hpr-engine --bench flight_counts --no-run 2>&1 | sed -n 's/.*Executable .*(\(.*\)).*/\1/p' | tail -1)
[ -x "$binary" ] || { echo "could not build the flight_counts bench" >&2; exit 1; }
slopes=false
if [ $# -eq 0 ]; then
  slopes=true
  set -- "calisto" "calisto integrated" "calisto-recorded" "interval:0.01" \
    "main:2.5" "main:2.5 integrated" "main:40" "main:40 integrated" \
    "tubes:1" "tubes:4" "tubes:16" "mc" "mc integrated"
fi
declare -A per_flight landing rows
count() { # CASE N [integrated] -> "instructions landing rows"
  local out
  out=$(valgrind --tool=callgrind --callgrind-out-file=/dev/null "$binary" "$@" 2>&1)
  echo "$(sed -n 's/.*Collected : \([0-9]*\).*/\1/p' <<<"$out") $(sed -n 's/^landing_s \([0-9.]*\) rows \([0-9]*\)$/\1 \2/p' <<<"$out")"
}
printf '%-22s %22s %10s %8s\n' "case" "instructions a flight" "landing" "rows"
for spec in "$@"; do
  read -r name rest <<<"$spec"
  read -r one land row <<<"$(count "$name" 1 $rest)"
  read -r many _ _ <<<"$(count "$name" $((1 + extra)) $rest)"
  per_flight[$spec]=$(echo "($many - $one) / $extra" | bc -l)
  landing[$spec]=${land:-0}
  rows[$spec]=${row:-0}
  printf '%-22s %22.0f %9s s %8s\n' "$spec" "${per_flight[$spec]}" "${landing[$spec]}" "${rows[$spec]}"
done
if $slopes; then
  slope() { echo "(${per_flight[$2]} - ${per_flight[$1]}) / ($3)" | bc -l; }
  printf 'a second of descent under the main, integrated: %.0f instructions\n' \
    "$(slope "main:2.5 integrated" "main:40 integrated" "${landing[main:40 integrated]} - ${landing[main:2.5 integrated]}")"
  printf 'a second of descent under the main, terminal:   %.0f instructions\n' \
    "$(slope "main:2.5" "main:40" "${landing[main:40]} - ${landing[main:2.5]}")"
  printf 'a body tube (1 to 16):                          %.0f instructions (%.1f%% of one tube'"'"'s flight)\n' \
    "$(slope "tubes:1" "tubes:16" 15)" "$(echo "100 * (${per_flight[tubes:16]} - ${per_flight[tubes:1]}) / 15 / ${per_flight[tubes:1]}" | bc -l)"
  printf 'a recorded row (a row a step to every 0.01 s):  %.0f instructions\n' \
    "$(slope "calisto-recorded" "interval:0.01" "${rows[interval:0.01]} - ${rows[calisto-recorded]}")"
fi
