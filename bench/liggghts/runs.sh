# One run of each code and its particle-steps/s, for bench/compare_liggghts and
# bench/compare_growth (sourced from bench/liggghts, where the inputs are).

# creepdem_rate TOML OUT [CPU]: creepdem on one thread (on CPU if given); prints its first
# stage's particle-steps/s from run.log.
creepdem_rate() {
  ${3:+taskset -c "$3"} ../../build/creepdem run "$1" --out "$2" --threads 1 >/dev/null
  grep -o '[0-9.e+]* particle-steps/s' "$2/run.log" | head -1 | cut -d' ' -f1
}

# liggghts_rate DIR SPHERES STEPS [CPU]: LIGGGHTS on one core (on CPU if given) with the input
# in.compare in DIR; prints spheres x steps over its loop time.
liggghts_rate() {
  local seconds
  seconds=$(cd "$1" && OMP_NUM_THREADS=1 ${4:+taskset -c "$4"} liggghts -in in.compare -echo none -log none 2>/dev/null |
            grep -o 'Loop time of [0-9.e+-]*' | awk '{print $4}')
  awk -v n="$2" -v s="$3" -v t="$seconds" 'BEGIN{printf "%.4g", n*s/t}'
}

# median VALUES...: the middle value (the upper middle of an even count).
median() { printf '%s\n' "$@" | sort -g | awk '{a[NR]=$1} END{print a[int((NR+1)/2)]}'; }
