# Sourced by the scripts that run an experiment over LCM against the simulated set (kill-matrix.sh,
# soak.sh): the launch file of the demo's robot and the experiment driving it. Needs $examples.

# write_sim_launch FILE CALIBRATION PLANT_AND_ACTUATE_RESTART TRACK_RESTART
write_sim_launch() {
  cat > "$1" <<YAML
nodes:
  - name: plant
    command: [swimbench, plant, --can, "udp:127.0.0.1:29101@29100", --config,
              $examples/mismatch-plant.yaml, --write-calibration, $2]
    restart: $3
  - name: actuate
    command: [swimbench, actuate, --can, "udp:127.0.0.1:29100@29101", --config,
              $examples/mismatch-actuate.yaml]
    restart: $3
  - name: track
    command: [swimbench, track, "lcm:CAMERA", --calib, $2, --publish, BODY_STATE, --out, /dev/null]
    restart: $4
    delay: 0.5
YAML
}

# write_sim_experiment FILE TRIALS IDENTIFY
write_sim_experiment() {
  cat > "$1" <<YAML
plant: $examples/mismatch-plant.yaml
actuate: $examples/mismatch-actuate.yaml
gait: $examples/two_mode_low_re.json
period_s: 1.0
trials: $2
measure_cycles: 2
identify: $3
grade: false
YAML
}

# trials_in EXPERIMENT_DIR: how many trials its store holds (0 before there is one; read-only,
# since sqlite3 would create the store if asked before the experiment does).
trials_in() {
  [ -f "$1/trials.sqlite" ] || { echo 0; return; }
  sqlite3 "file:$1/trials.sqlite?mode=ro" "SELECT COUNT(*) FROM trials" 2>/dev/null || echo 0
}
