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

# compare_codes NAME WORK: run_ours and run_theirs (functions of OUTPUT_DIR [CPU] printing
# particle-steps/s, defined by the caller) 5 times each in turn, then side by side; prints the
# runs, their medians and the ratios creepdem / NAME.
compare_codes() {
  local name=$1 work=$2 ours=() theirs=() rounds=() in_turn_cpu="" product a b round cpus
  # In turn, both on cpu 0: a VM's two vCPUs can differ in speed by a quarter (creepdem 20.6-21.1 M
  # on cpu 0, 15.8-16.3 M on cpu 1 of one such VM), so unpinned runs would compare the codes on
  # whichever vCPU the scheduler picked.
  command -v taskset >/dev/null && in_turn_cpu=0
  for run in 1 2 3 4 5; do
    ours+=("$(run_ours "$work/ours" $in_turn_cpu)")
    theirs+=("$(run_theirs "$work" $in_turn_cpu)")
  done
  local m_ours m_theirs
  m_ours=$(median "${ours[@]}") m_theirs=$(median "${theirs[@]}")
  printf 'creepdem  particle-steps/s: %s  median %s\n' "${ours[*]}" "$m_ours"
  printf '%-9s particle-steps/s: %s  median %s\n' "$name" "${theirs[*]}" "$m_theirs"
  awk -v a="$m_ours" -v b="$m_theirs" -v n="$name" 'BEGIN{printf "ratio creepdem / %s: %.2f\n", n, a/b}'
  # Side by side. creepdem's run is about a third of the other's, so it runs three times in a
  # row (their median counts) while the other runs once: the two overlap nearly throughout.
  if ! command -v taskset >/dev/null || (($(nproc) < 2)); then
    echo "side by side: skipped (needs taskset and two cores)"
    return 0
  fi
  for round in 1 2 3; do
    product=1
    for cpus in "0 1" "1 0"; do
      set -- $cpus
      (for again in 1 2 3; do run_ours "$work/ours_side" "$1"; done > "$work/ours_side.txt") &
      run_theirs "$work" "$2" > "$work/theirs_side.txt" &
      wait
      a=$(median $(cat "$work/ours_side.txt")) b=$(cat "$work/theirs_side.txt")
      echo "side by side, round $round: creepdem on cpu $1 $a, $name on cpu $2 $b"
      product=$(awk -v p="$product" -v a="$a" -v b="$b" 'BEGIN{print p * a / b}')
    done
    rounds+=("$(awk -v p="$product" 'BEGIN{printf "%.3f", sqrt(p)}')")
  done
  echo "side by side ratio creepdem / $name: ${rounds[*]}  median $(median "${rounds[@]}")"
}
