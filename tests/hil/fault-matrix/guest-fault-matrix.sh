#!/bin/sh
# /init of the fault-matrix guest (tests/hil/run-fault-matrix.sh): sets up vcan0 as
# guest-init.sh does, then runs each case with the plant (`boomrt sim --can vcan0`)
# and `boomrt-ecu` as two processes, the harness (fm-act) doing what the plant cannot
# (vcan0 down/up, SIGSTOP/SIGCONT of the ECU), judges each run from its run.csv and
# summary.json, and powers off. Every case ends in one BOOMRT_FM line, the whole
# run in one BOOMRT_HIL_RESULT line, which the host reads.
# Kernel command line: boomrt_fm_rate=HZ (control rate of both programs, default
# 1000), boomrt_fm_only=CASE[,CASE] (run only these), boomrt_fm_margin_ms=MS (TCG
# jitter allowance on every reaction bound, default 60), boomrt_fm_probe=HZ[,HZ..]
# (boomrt-ecu alone first, its loop report at each rate).
/bin/busybox --install -s /bin
export PATH=/bin:/usr/bin
export LD_LIBRARY_PATH=/lib/aarch64-linux-gnu
# Resolve every symbol at load: a lazy PLT fix-up on a function's first call costs
# the emulated ECU whole periods in its first ticks (overruns, a latched FAULT).
export LD_BIND_NOW=1
mount -t proc proc /proc
mount -t sysfs sysfs /sys
mount -t devtmpfs devtmpfs /dev 2>/dev/null
mkdir -p /tmp && mount -t tmpfs tmpfs /tmp
ip link set lo up
fail_setup() {
  echo "BOOMRT_HIL_RESULT pass=0 fail=1 total=1 setup_error=$1"
  poweroff -f
}
for m in can can-raw can-dev vcan; do
  insmod "/lib/modules/$m.ko" || fail_setup "insmod_$m"
done
ip link add dev vcan0 type vcan || fail_setup vcan_create
ip link set vcan0 up || fail_setup vcan_up
cmdline_value() { sed -n "s/.*$1=\\([^ ]*\\).*/\\1/p" /proc/cmdline; }
rate="$(cmdline_value boomrt_fm_rate)"; rate="${rate:-1000}"
only="$(cmdline_value boomrt_fm_only)"
margin_ms="$(cmdline_value boomrt_fm_margin_ms)"; margin_ms="${margin_ms:-60}"
ECU_RT=""; [ "$(cmdline_value boomrt_fm_no_rt)" = 1 ] && ECU_RT="--no-rt"
echo "BOOMRT_HIL guest: $(uname -r), $(nproc) CPUs, vcan0 up, rate ${rate} Hz, margin ${margin_ms} ms"

# The fault state machine's reaction times, from the machine file both programs run
# ([control.fault], [control.estimator] lost_after; the defaults of
# control::ReactionTimes where a key is absent). ControllerStatus goes out at 10 Hz
# (ecu::kEcuStatusPeriodUs), so the plant sees a state up to 100 ms late.
key() {  # key() TABLE KEY DEFAULT
  v="$(awk -v t="[$1]" -v k="$2" '$0 ~ /^\[/ { in_t = ($1 == t) } in_t && $1 == k && $2 == "=" { print $3; exit }' /fm/f450_boom.toml)"
  echo "${v:-$3}"
}
# Times in seconds become ticks as the executive makes them (control::ReactionTimes):
# rounded up, at least one; a sample's age counts whole periods on top of this tick.
ticks_of_s() { awk -v s="$1" -v r="$rate" 'BEGIN { t = s * r - 1e-9; n = int(t); if (n < t) n++; if (n < 1) n = 1; print n }'; }
age_ticks_of_s() { awk -v s="$1" -v r="$rate" 'BEGIN { print 1 + int(s * r + 1e-9) }'; }
STALE_TICKS="$(ticks_of_s "$(key control.fault stale_after 0.01)")"
# A sample may be input_max_age old and still valid: the stale count starts that much later.
INPUT_AGE="$(age_ticks_of_s "$(key control.fault input_max_age 0)")"
STALE_TICKS=$((STALE_TICKS + INPUT_AGE - 1))
STARTUP_TICKS="$(ticks_of_s "$(key control.fault startup_timeout 2.0)")"
OVERRUN_LIMIT="$(key control.fault overrun_limit 5)"
OVERRUN_WINDOW="$(ticks_of_s "$(key control.fault overrun_window 1.0)")"
ESTIMATOR_LOST_TICKS="$(ticks_of_s "$(key control.estimator lost_after 0.05)")"
# The tilt sensor: silent, its attitude is invalid from [sensors.tilt] timeout after
# its last frame, and holds the boom hold_after later (core defaults where absent).
TILT_TIMEOUT_S="$(key sensors.tilt timeout 0.05)"
TILT_HOLD_AFTER_S="$(key sensors.tilt hold_after 0.03)"
STATUS_MS=100; CMD_TIMEOUT_MS=20; HOLD_TOL=0.02
# While the ECU reports RUN no joint may leave the box between where the boom was when
# the operator's set point went out and the set point by more than PATH_TOL (rad or m),
# and a run that ends in RUN must end within END_TOL of the set point: an interrupted
# move resumes and arrives. (Two-loop lockstep on the host: at most 0.083 and 0.021.)
PATH_TOL=0.10; END_TOL=0.05
dt="$(awk -v r="$rate" 'BEGIN { printf "%.9g", 1 / r }')"
ms_of_ticks() { awk -v n="$1" -v r="$rate" 'BEGIN { printf "%.1f", n * 1000 / r }'; }
# $1 <= $2 (floats)
le() { awk -v a="$1" -v b="$2" 'BEGIN { exit !(a <= b) }'; }
json_num() { grep -o "\"$2\":[^,}]*" "$1" | head -n 1 | cut -d: -f2; }
json_str() { grep -o "\"$2\":\"[^\"]*\"" "$1" | head -n 1 | cut -d: -f2 | tr -d '"'; }

pass=0; failn=0; total=0
ECU_PID=""
start_ecu() {  # $1 out dir, $2 seconds
  # One vCPU each: the ECU's loop on CPU 1, the plant on CPU 0. The guest runs as
  # root, so the ECU gets what it would on a target: SCHED_FIFO and locked memory
  # (boomrt_fm_no_rt=1: --no-rt instead).
  /fm/boomrt-ecu --can vcan0 --config /fm/f450_boom.toml $ECU_RT --cpu 1 --rate "$rate" --seconds "$2" \
    >"$1/ecu.out" 2>"$1/ecu.log" &
  ECU_PID=$!
}
stop_ecu() {  # $1 out dir
  kill -CONT "$ECU_PID" 2>/dev/null
  kill -TERM "$ECU_PID" 2>/dev/null
  wait "$ECU_PID" 2>/dev/null
  # "loop: T ticks at R Hz, K overruns (skipped releases) in M ticks, ..." -> M/K
  ECU_OVERRUNS="$(sed -n 's/^loop: \([0-9]*\) ticks.* \([0-9]*\) overruns (skipped releases) in \([0-9]*\) ticks.*/\3_ticks_\2_skipped_of_\1/p' "$1/ecu.log" | head -n 1)"
  ECU_STATE="$(sed -n 's/.*state \([a-zA-Z-]*\).*/\1/p' "$1/ecu.log" | tail -n 1)"
}
wanted() { [ -z "$only" ] || echo ",$only," | grep -q ",$1,"; }

# One case: the ECU, the plant and the harness's actions, then the judgement.
#  $1 case  $2 expected reaction: hold | fault | none | actuators
#  $3 bound on detection [ms from the fault's start] for hold/fault, on the actuators'
#     hold for actuators  $4 expected fault code ("" = any): the FAULT's for fault,
#     the cause the HOLD reports for hold
#  $5 recovery expected: yes | no   $6.. fm-act actions (with PID for the ECU's pid)
# A case whose ECU was not running when its fault started tested nothing. It is run
# again (up to 3 attempts) only when the judge can name an emulator artefact for it
# (ARTEFACT: a start-up still in INIT, an overrun-burst FAULT in a case that stalls
# nothing); the artefact of every retried attempt is printed and goes into the table.
# Any other state (HOLD, a FAULT of another cause) fails the case at once.
run_case() {
  wanted "$1" || return 0
  total=$((total + 1))
  attempt=1
  retries=""
  while :; do
    PRECONDITION_FAILED=0; ARTEFACT=""
    run_case_once "$@"
    [ "$PRECONDITION_FAILED" = 1 ] && [ -n "$ARTEFACT" ] && [ "$attempt" -lt 3 ] || break
    echo "BOOMRT_FM_RETRY $1 attempt $attempt: $ARTEFACT"
    retries="${retries:+$retries; }attempt $attempt: $ARTEFACT"
    attempt=$((attempt + 1))
  done
  echo "$CASE_LINE attempts=$attempt retries=\"${retries:-none}\""
  if [ "$CASE_PASS" = 1 ]; then pass=$((pass + 1)); else failn=$((failn + 1)); fi
}

run_case_once() {
  c="$1"; expect="$2"; bound_ms="$3"; want_code="$4"; want_rec="$5"; shift 5
  rm -rf "/tmp/out/$c"
  out="/tmp/out/$c"; mkdir -p "$out"
  scen="/fm/cases/$c.toml"
  dur="$(sed -n 's/^duration = //p' "$scen")"
  t_case=$(date +%s)
  # The ECU first, and the plant once the ECU's loop runs and its first ticks (page
  # faults, cold caches: overruns in an emulator) are a second behind it, so they
  # cannot join the case's own overruns in one window.
  start_ecu "$out" "$(awk -v d="$dur" 'BEGIN { print d + 60 }')"
  i=0
  until grep -q "controller" "$out/ecu.log" 2>/dev/null || [ $i -ge 100 ]; do sleep 0.1; i=$((i + 1)); done
  sleep 1.2
  dump_pid=""
  if [ $# -gt 0 ]; then
    # The harness acts on the guest's clock; the plant logs its own time, which falls
    # behind whenever it catches up after a hiccup. The arrival of each period's
    # JointPositions frame 0 (0x08FF1081) maps one onto the other.
    candump -L vcan0,08FF1081:1FFFFFFF >"$out/pos.log" 2>/dev/null &
    dump_pid=$!
    sleep 0.2
  fi
  taskset -c 0 /fm/boomrt sim --can vcan0 --scenario "$scen" --config /fm/f450_boom.toml --rate "$rate" \
    --out "$out" --no-plots >"$out/sim.out" 2>"$out/sim.log" &
  sim_pid=$!
  act_pid=""
  if [ $# -gt 0 ]; then
    acts=""
    for a in "$@"; do acts="$acts $(echo "$a" | sed "s/PID/$ECU_PID/")"; done
    # shellcheck disable=SC2086
    /fm/fm-act vcan0 $acts >"$out/act.out" 2>"$out/act.log" &
    act_pid=$!
  fi
  wait "$sim_pid"; sim_rc=$?
  if [ -n "$act_pid" ]; then wait "$act_pid"; act_rc=$?; else act_rc=0; fi
  [ -n "$dump_pid" ] && { kill "$dump_pid" 2>/dev/null; wait "$dump_pid" 2>/dev/null; }
  ip link set vcan0 up
  stop_ecu "$out"
  judge_case "$c" "$expect" "$bound_ms" "$want_code" "$want_rec" "$sim_rc" "$act_rc" "$(( $(date +%s) - t_case ))"
}

# The ECU's reaction to a harness fault from its transition log (boomrt-ecu's
# "  transition: t=S s tick N FROM -> TO" lines) and fm-act's first and last action
# (mono=S): run_before (1: RUN at the first action), hold_ms (first RUN -> HOLD
# after it), run_ms (first -> RUN after the last action), reaction, fault_cause.
ecu_log_reaction() {  # $1 out dir
  awk '
    FNR == NR { if ($1 == "FM_ACT") { for (i = 2; i <= NF; ++i) if ($i ~ /^mono=/) m = substr($i, 6) + 0
                                      if (na == 0) first = m; last = m; ++na }
                next }
    $1 == "transition:" { t = substr($2, 3) + 0; from = $6; to = $8
      if (t < first) state = to
      else {
        if (to == "HOLD" && hold == "") hold = t
        if (to == "FAULT" && fault == "") { fault = t; cause = $10 + 0 }
        if (to == "RUN" && t >= last && run == "") run = t
      } }
    END {
      reaction = (hold == "") ? "none" : "HOLD"; if (fault != "") reaction = (hold == "") ? "FAULT" : "HOLD->FAULT"
      printf "run_before=%d hold_ms=%s run_ms=%s fault_ms=%s reaction=%s fault_cause=%s\n", state == "RUN",
        hold == "" ? "-" : sprintf("%.0f", (hold - first) * 1000), run == "" ? "-" : sprintf("%.0f", (run - last) * 1000),
        fault == "" ? "-" : sprintf("%.0f", (fault - first) * 1000),
        reaction, fault == "" ? "-" : cause }
  ' "$1/act.out" "$1/ecu.log"
}

judge_case() {
  c="$1"; expect="$2"; bound_ms="$3"; want_code="$4"; want_rec="$5"; sim_rc="$6"; act_rc="$7"; wall_case="$8"
  out="/tmp/out/$c"; s="$out/summary.json"; why=""
  if [ "$sim_rc" -ne 0 ] || [ ! -s "$s" ] || [ ! -s "$out/run.csv" ]; then
    why="plant_exit_$sim_rc/no_outputs"
    echo "BOOMRT_FM_LOG $c sim.log: $(tail -n 5 "$out/sim.log" | tr '\n' '|')"
    echo "BOOMRT_FM_LOG $c ecu.log: $(tail -n 5 "$out/ecu.log" | tr '\n' '|')"
    CASE_LINE="BOOMRT_FM case=$c pass=0 why=\"$why\""; CASE_PASS=0; return
  fi
  [ "$act_rc" -eq 0 ] || why="$why harness_exit_$act_rc"
  echo "BOOMRT_FM_SUMMARY $c $(cat "$s")"
  echo "BOOMRT_FM_ECU $c $(grep -E '^loop:|^  can:|^  node:|^  tilt:|^  estimator:|^  fault:|^  transition' "$out/ecu.log" | tr '\n' '|')"
  [ -s "$out/act.out" ] && echo "BOOMRT_FM_ACT $c $(tr '\n' ' ' <"$out/act.out")"
  fstart="$(grep -o '"faults":\[{[^]]*' "$s" | grep -o '"start_s":[^,]*' | head -n 1 | cut -d: -f2)"
  fend="$(grep -o '"faults":\[{[^]]*' "$s" | grep -o '"end_s":[^,]*' | head -n 1 | cut -d: -f2)"
  fstart="${fstart:-0}"; fend="${fend:-0}"
  if [ -s "$out/act.out" ] && [ -s "$out/pos.log" ]; then
    # The harness's first and last action in the plant's time: the period whose
    # positions frame went out when the action was done (frame k: period k).
    map="$(awk -v dt="$dt" '
      FNR == NR { d[++na] = substr($4, 6) + 0; if ($2 == "down") down = 1; next }
      { t = substr($1, 2, length($1) - 2) + 0; if (k == 0) t0 = t; rel = t - t0
        lag = rel - k * dt; if (lag > maxlag) maxlag = lag
        for (i = 1; i <= na; ++i) if (!(i in at) && rel >= d[i] - 1e-9) at[i] = k * dt
        ++k }
      # While vcan0 is down the plant sends nothing and frame k is no longer period k:
      # the end of a bus-down is its start plus the planned length.
      # candump ends when the link goes down: then the fault started in the period
      # after the last frame it saw.
      END { if (!(1 in at) && k > 0) at[1] = k * dt
            if (down && (1 in at)) at[na] = at[1] + d[na] - d[1]
            printf "%.4f %.4f %.4f", (1 in at) ? at[1] : -1, (na in at) ? at[na] : -1, maxlag }
    ' "$out/act.out" "$out/pos.log")"
    m_start="${map%% *}"; rest="${map#* }"; m_end="${rest%% *}"; PLANT_LAG="${rest#* }"
    echo "BOOMRT_FM_MAP $c harness actions at plant t = $m_start .. $m_end s (planned $fstart .. $fend), plant behind the guest clock by up to $PLANT_LAG s"
    if [ "$m_start" != "-1.0000" ] && [ "$m_end" != "-1.0000" ]; then fstart="$m_start"; fend="$m_end"; fi
  fi
  j="$(awk -F, -v start="$fstart" -v end="$fend" -v dt="$dt" -f /fm/judge-case.awk "$out/run.csv")"
  echo "BOOMRT_FM_RUN $c $j"
  get() { echo "$j" | tr ' ' '\n' | sed -n "s/^$1=//p"; }
  rows="$(get rows)"; badrows="$(get badrows)"; tgaps="$(get tgaps)"
  csv_rows="$(json_num "$s" csv_rows)"; interrupted="$(json_num "$s" interrupted)"
  sim_s="$(json_num "$s" simulated_s)"; wall_s="$(json_num "$s" wall_time_s)"
  driven="$(grep -o '"driven_while_not_running_periods":[^,}]*' "$s" | head -n 1 | cut -d: -f2)"
  plant_det="$(grep -o '"detected_after_ms":[^,}]*' "$s" | head -n 1 | cut -d: -f2)"
  plant_reac="$(grep -o '"reaction":"[^"]*"' "$s" | head -n 1 | cut -d: -f2 | tr -d '"')"
  expected_rows="$(awk -v d="$(json_num "$s" duration_s)" -v r="$rate" 'BEGIN { printf "%d", d * r + 1.5 }')"
  # Nothing logged is lost: one complete row per period, as many as the summary says.
  [ "$rows" = "$expected_rows" ] && [ "$rows" = "$(printf '%.0f' "$csv_rows")" ] || why="$why rows_${rows}_of_${expected_rows}"
  [ "$badrows" = 0 ] || why="$why incomplete_rows_$badrows"
  [ "$tgaps" = 0 ] || why="$why time_gaps_$tgaps"
  [ "$interrupted" = false ] || why="$why interrupted"
  if [ "$(get run_before)" != 1 ]; then
    PRECONDITION_FAILED=1
    case "$(get mode_at_start):$(( $(get code_at_start) % 256 ))" in
      0:*) why="$why ecu_still_in_INIT_at_fault"; ARTEFACT="emulator: start-up still in INIT when the fault started" ;;
      5:3) why="$why ecu_overrun_FAULT_before_fault"; ARTEFACT="emulator: overrun-burst FAULT (cause 3) before the fault started" ;;
      *) why="$why ecu_not_running_before_fault_mode_$(get mode_at_start)_code_$(get code_at_start)" ;;
    esac
  fi
  det_t="$(get det_t)"; fault_t="$(get fault_t)"; rec_t="$(get rec_t)"; act_t="$(get act_t)"
  det_ms="$(awk -v t="$det_t" -v s="$fstart" 'BEGIN { if (t < 0) print "-"; else printf "%.0f", (t - s) * 1000 }')"
  fault_ms="$(awk -v t="$fault_t" -v s="$fstart" 'BEGIN { if (t < 0) print "-"; else printf "%.0f", (t - s) * 1000 }')"
  act_ms="$(awk -v t="$act_t" -v s="$fstart" 'BEGIN { if (t < 0) print "-"; else printf "%.0f", (t - s) * 1000 }')"
  rec="no"; [ "$rec_t" != "-1.0000" ] && rec="yes, at $(awk -v t="$rec_t" 'BEGIN { printf "%.2f", t }') s"
  [ "$want_rec" = any ] && [ "$det_t" = "-1.0000" ] && rec="n/a (stayed running)"
  [ "$want_rec" = no ] && [ "$rec" = no ] && rec="no (latched)"
  reaction="none"
  case "$(get det_mode)" in 3) reaction=HOLD ;; 5) reaction=FAULT ;; 0) reaction=INIT ;; -1) reaction=silent ;; esac
  [ "$fault_t" != "-1.0000" ] && [ "$reaction" = HOLD ] && reaction="HOLD->FAULT"
  code="$(get fault_code)"
  if [ "$expect" = ecu-hold ]; then
    # The bus carries no status while it is down, and the HOLD ends soon after it is
    # back: the ECU's own transition log (CLOCK_MONOTONIC, as fm-act's mono=) says
    # when it held and when it ran again.
    e="$(ecu_log_reaction "$out")"
    echo "BOOMRT_FM_ECULOG $c $e"
    eget() { echo "$e" | tr ' ' '\n' | sed -n "s/^$1=//p"; }
    [ "$(eget run_before)" = 1 ] || { why="$why ecu_log_not_running_before_fault"; PRECONDITION_FAILED=1
      [ "$(get mode_at_start)" = 0 ] && ARTEFACT="emulator: start-up still in INIT when the link went down"; }
    det_ms="$(eget hold_ms)"; reaction="$(eget reaction)"
    rec="no"; [ "$(eget run_ms)" != "-" ] && rec="yes, $(eget run_ms) ms after the link was up"
    [ "$(eget fault_cause)" = "-" ] || code="$(eget fault_cause)"
  fi
  if [ "$expect" = fault ] && [ -s "$out/act.out" ]; then
    # A harness-driven FAULT (the overrun burst) is timed on the clock the harness acts
    # on: the ECU's transition log against fm-act's first action (CLOCK_MONOTONIC both).
    # The plant's logged time falls behind the guest clock after an emulator hiccup, and
    # judged from run.csv the FAULT looked 60-330 ms later than the ECU took it.
    e="$(ecu_log_reaction "$out")"
    echo "BOOMRT_FM_ECULOG $c $e"
    efault="$(echo "$e" | tr ' ' '\n' | sed -n 's/^fault_ms=//p')"
    [ -n "$efault" ] && fault_ms="$efault"
  fi
  # An overrun-burst FAULT in a case that stalls nothing is the emulator's (the host's
  # load stretching TCG ticks), not a reaction to the fault under test: the run
  # tested nothing and is run again, as a start-up that never reached RUN is.
  case "$reaction" in
    *FAULT*) if [ "$want_code" != 3 ] && [ $((code % 256)) = 3 ]; then
               why="$why emulator_overrun_fault"; PRECONDITION_FAILED=1
               ARTEFACT="emulator: overrun-burst FAULT (cause 3) in a case that stalls nothing"
             fi ;;
  esac
  case "$expect" in
    hold|ecu-hold)
      [ "$reaction" = HOLD ] || why="$why reaction_${reaction}_not_HOLD"
      [ "$det_ms" != "-" ] && le "$det_ms" "$bound_ms" || why="$why detected_${det_ms}ms_over_${bound_ms}ms"
      # A HOLD that reports its cause (the tilt sensor's attitude: 10) reports that one.
      [ -z "$want_code" ] || [ $(( $(get det_code) % 256 )) = "$want_code" ] ||
        why="$why hold_cause_$(( $(get det_code) % 256 ))_not_${want_code}" ;;
    fault)
      [ "$fault_ms" != "-" ] || why="$why no_FAULT"
      [ "$fault_ms" != "-" ] && { le "$fault_ms" "$bound_ms" || why="$why fault_${fault_ms}ms_over_${bound_ms}ms"; }
      # fault_code = cause | envelope reason << 8 (ecu::fault_code)
      [ -z "$want_code" ] || [ $((code % 256)) = "$want_code" ] || why="$why fault_cause_$((code % 256))_not_${want_code}"
      [ "$(get effort_nr)" = 0 ] || why="$why effort_while_fault_$(get effort_nr)" ;;
    none|actuators)
      [ "$det_ms" = "-" ] || why="$why ecu_reacted_${reaction}_at_${det_ms}ms" ;;
  esac
  if [ "$expect" = actuators ] || [ "$expect" = ecu-hold ]; then
    # The ECU cannot say anything while it is stopped: the boom's actuators hold on
    # their own when commands stop (20 ms timeout).
    act_lim="$bound_ms"; [ "$expect" = ecu-hold ] && act_lim="$act_bound"
    [ "$act_ms" != "-" ] && le "$act_ms" "$act_lim" || why="$why actuators_held_${act_ms}ms_over_${act_lim}ms"
  fi
  case "$want_rec" in
    yes) [ "$rec_t" != "-1.0000" ] || [ "$expect" = ecu-hold ] || why="$why not_recovered"
         [ "$expect" != ecu-hold ] || [ "${rec#yes}" != "$rec" ] || why="$why not_recovered" ;;
    no) [ "$rec_t" = "-1.0000" ] || why="$why ran_again_after_its_hold_${rec_t}s" ;;
  esac
  # A latched FAULT clears only on an operator's reset, which no case sends.
  [ "$(get run_after_fault_t)" = "-1.0000" ] || why="$why latched_fault_cleared_at_$(get run_after_fault_t)s"
  # Judged on what the boom does while the ECU says it runs.
  path_dev="$(json_num "$s" max_path_deviation_while_running)"; end_err="$(json_num "$s" final_set_point_error)"
  le "${path_dev:-9}" "$PATH_TOL" || why="$why left_its_path_by_${path_dev}_while_running"
  if [ "$(json_str "$s" ecu_final_mode)" = run ]; then
    le "${end_err:-9}" "$END_TOL" || why="$why ended_${end_err}_from_its_set_point_while_running"
  fi
  # Held or stopped, never driven by stale data.
  [ "$(printf '%.0f' "${driven:-0}")" = 0 ] || why="$why driven_while_not_running_${driven}"
  le "$(get held_disp)" "$HOLD_TOL" || why="$why moved_$(get held_disp)_while_not_running"
  realtime="$(awk -v w="$wall_s" -v s="$sim_s" 'BEGIN { printf "%.2f", w / s }')"
  shown_det="$det_ms ms"; [ "$det_ms" = "-" ] && shown_det="-"
  [ "$expect" = fault ] && [ "$reaction" = "HOLD->FAULT" ] && shown_det="$det_ms ms (FAULT $fault_ms ms)"
  [ "$expect" = actuators ] && shown_det="- (actuators held $act_ms ms)"
  [ "$expect" = ecu-hold ] && shown_det="$det_ms ms (ECU log; actuators held $act_ms ms)"
  shown_reac="$reaction"; [ "$fault_t" != "-1.0000" ] && shown_reac="$reaction (cause $((code % 256)))"
  p=1; [ -z "$why" ] || p=0
  CASE_LINE="BOOMRT_FM case=$c pass=$p detected=\"$shown_det\" reaction=\"$shown_reac\" recovered=\"$rec\" plant_detected_ms=${plant_det} plant_reaction=${plant_reac} driven=${driven} held_disp=$(get held_disp) fault_disp=$(get flt_disp) path_dev=${path_dev} end_err=${end_err} rows=$rows wall_over_sim=$realtime ecu_overruns=${ECU_OVERRUNS:-?} ecu_state=${ECU_STATE:-?} wall_case_s=$wall_case why=\"${why# }\""
  CASE_PASS=$p
  echo "BOOMRT_FM_ATTEMPT $CASE_LINE"
}

# Start-up with no sensors: boomrt-ecu alone; its ControllerStatus (0x18FF0380, mode
# in the high nibble of byte 1) must go INIT -> FAULT(startup timeout, code 1) after
# startup_timeout, never actuating (JointCommands 0x18FF2080.., mode byte).
# Then the plant connects: the FAULT is latched, the boom is never driven.
startup_case() {
  c=startup-no-sensors
  wanted "$c" || return 0
  total=$((total + 1))
  out="/tmp/out/$c"; mkdir -p "$out"
  t_case=$(date +%s)
  candump -L vcan0,18FF0380:1FFFFFFF >"$out/status.log" 2>/dev/null &
  dump_pid=$!
  sleep 0.3
  start_ecu "$out" 60
  until_s="$(awk -v n="$STARTUP_TICKS" -v r="$rate" 'BEGIN { printf "%.0f", n / r + 1.5 }')"
  sleep "$until_s"
  taskset -c 0 /fm/boomrt sim --can vcan0 --scenario /fm/cases/$c.toml --config /fm/f450_boom.toml --rate "$rate" \
    --out "$out" --no-plots >"$out/sim.out" 2>"$out/sim.log"
  sim_rc=$?
  kill "$dump_pid" 2>/dev/null; wait "$dump_pid" 2>/dev/null
  stop_ecu "$out"
  # (t) vcan0 18FF0380#XXYY...: mode = high nibble of byte 1.
  # (t) vcan0 18FF0380#B0B1B2B3..: mode = high nibble of B1, fault code = B2 + 256 B3.
  st="$(awk 'function hx(s) { return index("0123456789ABCDEF", toupper(s)) - 1 }
             { t = substr($1, 2, length($1) - 2) + 0; split($3, p, "#"); m = hx(substr(p[2], 3, 1));
               if (first == "") first = t
               if (m == 5 && ft == "") { ft = t; code = 16 * hx(substr(p[2], 5, 1)) + hx(substr(p[2], 6, 1)) + 256 * (16 * hx(substr(p[2], 7, 1)) + hx(substr(p[2], 8, 1))) }
               if (m == 2) ran = 1; n++ }
             END { printf "%.6f %s %d %d %d", first, ft == "" ? "-" : sprintf("%.6f", ft), ran, n, code }' "$out/status.log")"
  echo "BOOMRT_FM_RUN $c status_frames (first_t fault_t ran count code): $st"
  echo "BOOMRT_FM_LOG $c status changes: $(awk '{ print $1, "mode=" substr($3, 12, 1), $3 }' "$out/status.log" | uniq -f 1 -w 7 | head -n 6 | tr '\n' '|')"
  first_t="$(echo "$st" | cut -d' ' -f1)"; fault_t="$(echo "$st" | cut -d' ' -f2)"; ran="$(echo "$st" | cut -d' ' -f3)"
  STARTUP_CODE="$(echo "$st" | cut -d' ' -f5)"
  startup_why=""
  [ "$fault_t" = "-" ] && fault_t=""
  [ -z "$fault_t" ] || [ $((STARTUP_CODE % 256)) = 1 ] || startup_why="fault_cause_$((STARTUP_CODE % 256))_not_1"
  if [ -z "$fault_t" ] || [ -z "$first_t" ]; then
    startup_why="no_FAULT_status"
    STARTUP_DET="-"
  else
    STARTUP_DET="$(awk -v a="$first_t" -v b="$fault_t" 'BEGIN { printf "%.0f", (b - a) * 1000 }')"
    lo="$(awk -v n="$STARTUP_TICKS" -v r="$rate" -v s="$STATUS_MS" 'BEGIN { printf "%.0f", n * 1000 / r - s }')"
    hi="$(awk -v n="$STARTUP_TICKS" -v r="$rate" -v s="$STATUS_MS" -v m="$margin_ms" 'BEGIN { printf "%.0f", n * 1000 / r + s + m }')"
    { le "$lo" "$STARTUP_DET" && le "$STARTUP_DET" "$hi"; } || startup_why="startup_fault_${STARTUP_DET}ms_not_in_${lo}..${hi}"
  fi
  [ "$ran" = 0 ] || startup_why="$startup_why ran_without_sensors"
  # The timeout counts ticks, and a release the loop skipped after an overrun is no tick:
  # the fault comes that many periods later.
  skipped="$(echo "${ECU_OVERRUNS:-}" | sed -n 's/.*_ticks_\([0-9]*\)_skipped.*/\1/p')"
  if [ -n "$skipped" ] && [ -n "$fault_t" ] && [ -n "$startup_why" ] && [ "${startup_why#startup_fault_}" != "$startup_why" ]; then
    hi2="$(awk -v h="$hi" -v k="$skipped" -v r="$rate" 'BEGIN { printf "%.0f", h + k * 1000 / r }')"
    le "$STARTUP_DET" "$hi2" && le "$lo" "$STARTUP_DET" && startup_why=""
  fi
  STARTUP_WHY="$startup_why"
  judge_startup "$sim_rc" "$(( $(date +%s) - t_case ))"
}

judge_startup() {
  c=startup-no-sensors; out="/tmp/out/$c"; s="$out/summary.json"; why="$STARTUP_WHY"
  if [ "$1" -ne 0 ] || [ ! -s "$s" ]; then
    echo "BOOMRT_FM case=$c pass=0 why=\"plant_exit_$1 $why\""; failn=$((failn + 1)); return
  fi
  echo "BOOMRT_FM_SUMMARY $c $(cat "$s")"
  j="$(awk -F, -v start=0 -v end="$(json_num "$s" duration_s)" -v dt="$dt" -f /fm/judge-case.awk "$out/run.csv")"
  echo "BOOMRT_FM_RUN $c $j"
  get() { echo "$j" | tr ' ' '\n' | sed -n "s/^$1=//p"; }
  rows="$(get rows)"
  expected_rows="$(awk -v d="$(json_num "$s" duration_s)" -v r="$rate" 'BEGIN { printf "%d", d * r + 1.5 }')"
  [ "$rows" = "$expected_rows" ] && [ "$(get badrows)" = 0 ] && [ "$(get tgaps)" = 0 ] || why="$why rows_${rows}_of_${expected_rows}"
  # The plant saw only FAULT (code 1) and the actuators were never given effort.
  [ "$(get det_mode)" = 5 ] && [ $(( $(get fault_code) % 256 )) = 1 ] || why="$why plant_saw_mode_$(get det_mode)_code_$(get fault_code)"
  effort="$(json_num "$s" effort_periods)"
  [ "$(printf '%.0f' "$effort")" = 0 ] || why="$why effort_periods_$effort"
  [ "$(json_str "$s" ecu_final_mode)" = fault ] || why="$why final_mode_$(json_str "$s" ecu_final_mode)"
  le "$(get flt_disp)" "$HOLD_TOL" || why="$why moved_$(get flt_disp)"
  p=1; [ -z "$why" ] || p=0
  echo "BOOMRT_FM case=$c pass=$p detected=\"${STARTUP_DET} ms\" reaction=\"INIT->FAULT (cause $((${STARTUP_CODE:-0} % 256)))\" recovered=\"no (latched)\" driven=0 effort_periods=$effort fault_disp=$(get flt_disp) rows=$rows ecu_overruns=${ECU_OVERRUNS:-?} ecu_state=${ECU_STATE:-?} wall_case_s=$2 why=\"${why# }\""
  if [ "$p" = 1 ]; then pass=$((pass + 1)); else failn=$((failn + 1)); fi
}

M="$margin_ms"
hold_bound="$(awk -v n="$STALE_TICKS" -v r="$rate" -v s="$STATUS_MS" -v m="$M" 'BEGIN { printf "%.0f", n * 1000 / r + s + m }')"
lost_bound="$(awk -v n="$ESTIMATOR_LOST_TICKS" -v r="$rate" -v s="$STATUS_MS" -v m="$M" 'BEGIN { printf "%.0f", n * 1000 / r + s + m }')"
# Bus down 300 ms: judged from the ECU's own transition log (no status period): the
# last sample may have arrived up to a period before the link went down.
bus_bound="$(awk -v n="$STALE_TICKS" -v r="$rate" -v m="$M" 'BEGIN { printf "%.0f", (n + 1) * 1000 / r + m }')"
# Tilt silence: the sensor's last frame may precede the fault's start by one period
# (10 ms, or one loop period when that is longer), and a tick's wake-up adds one more.
tilt_bound="$(awk -v t="$TILT_TIMEOUT_S" -v h="$TILT_HOLD_AFTER_S" -v r="$rate" -v s="$STATUS_MS" -v m="$M" 'BEGIN { p = 1000 / r; if (p < 10) p = 10; printf "%.0f", (t + h) * 1000 + p + 1000 / r + s + m }')"
act_bound="$(awk -v t="$CMD_TIMEOUT_MS" -v r="$rate" -v m="$M" 'BEGIN { printf "%.0f", t + 2000 / r + m }')"
# Overrun burst: six 40 ms stalls 150 ms apart; the overrun_limit-th ends at
# 40 + 150 (limit - 1) ms (0.64 s for 5), its overrun is seen on the next tick.
burst_bound="$(awk -v k="$OVERRUN_LIMIT" -v s="$STATUS_MS" -v m="$M" -v r="$rate" 'BEGIN { printf "%.0f", 40 + 150 * (k - 1) + 2000 / r + s + m }')"
echo "BOOMRT_HIL fault config [ticks at ${rate} Hz]: stale_after + input_max_age = $STALE_TICKS, startup_timeout $STARTUP_TICKS, overrun_limit $OVERRUN_LIMIT in overrun_window $OVERRUN_WINDOW, estimator lost_after $ESTIMATOR_LOST_TICKS; $(grep -E '^(law|ct_natural_frequency|kp|kd) = ' /fm/f450_boom.toml | cut -d'#' -f1 | tr '\n' ' ')"
echo "BOOMRT_HIL bounds [ms]: hold $hold_bound, estimator-lost fault $lost_bound, bus-down $bus_bound, actuators $act_bound, overrun burst $burst_bound, tilt silence $tilt_bound (ticks of $(ms_of_ticks 1) ms + ${STATUS_MS} ms status period + ${M} ms margin)"

mkdir -p /tmp/out
# boomrt_fm_probe=HZ[,HZ..]: first, boomrt-ecu alone for 4 s at each rate, its loop
# report on the console (does the emulated guest keep the rate?).
probe="$(cmdline_value boomrt_fm_probe)"
for r in $(echo "$probe" | tr ',' ' '); do
  mkdir -p "/tmp/out/probe-$r"
  /fm/boomrt-ecu --can vcan0 --config /fm/f450_boom.toml $ECU_RT --cpu 1 --rate "$r" --seconds 4 \
    >/dev/null 2>"/tmp/out/probe-$r/ecu.log"
  sed "s/^/BOOMRT_FM_PROBE $r Hz: /" "/tmp/out/probe-$r/ecu.log"
done
t_all=$(date +%s)
# Warm-up: TCG translates code the first time it runs, and keys its translations by
# physical page, so a first boomrt-ecu run (whose first ticks would overrun while
# being translated) primes every later one. Its result is not judged.
mkdir -p /tmp/out/warm-up
/fm/boomrt-ecu --can vcan0 --config /fm/f450_boom.toml $ECU_RT --cpu 1 --rate "$rate" --seconds 2 \
  >/dev/null 2>/tmp/out/warm-up/ecu.log
echo "BOOMRT_HIL warm-up: $(grep '^loop:' /tmp/out/warm-up/ecu.log)"
startup_case
run_case sensor-silence hold "$hold_bound" "" yes
run_case frozen-counter hold "$hold_bound" "" yes
run_case counter-jump hold "$hold_bound" "" yes
run_case crc-corruption hold "$hold_bound" "" yes
run_case angle-jump fault "$lost_bound" 4 no
run_case tilt-silence hold "$tilt_bound" 10 yes
run_case command-flood none 0 "" any
run_case bus-down ecu-hold "$bus_bound" "" yes 1.0:down 1.3:up
run_case ecu-stall actuators "$act_bound" "" any 1.0:stop:PID 1.1:cont:PID
run_case overrun-burst fault "$burst_bound" 3 no \
  1.0:stop:PID 1.04:cont:PID 1.15:stop:PID 1.19:cont:PID 1.3:stop:PID 1.34:cont:PID \
  1.45:stop:PID 1.49:cont:PID 1.6:stop:PID 1.64:cont:PID 1.75:stop:PID 1.79:cont:PID
echo "BOOMRT_HIL guest: matrix took $(( $(date +%s) - t_all )) s"
echo "BOOMRT_HIL_RESULT pass=$pass fail=$failn total=$total"
poweroff -f
