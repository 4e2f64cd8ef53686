#!/usr/bin/env bash
# Calibrates a plant's simulated camera the tank's way: rendered chessboard and marker views of
# the plant's own camera (`calibrate views`), then `calibrate intrinsics` and `calibrate tank`.
# Prints the calibration file's path. For the benchmark scripts that run experiments on plants.
#   scripts/calibrate-plant-camera.sh BUILD_DIR PLANT_FILE OUT_DIR
set -euo pipefail
build=$1 plant=$2 views=$3
cal="$views/calibration.yaml"
"$build/swimbench" calibrate views "$plant" --out "$views" > /dev/null
"$build/swimbench" calibrate intrinsics "$views"/board-*.png --board chessboard:9x6:0.025 --out "$cal" > /dev/null
"$build/swimbench" calibrate tank "$views/tank-floor.png" --markers "$views/markers.json" --calib "$cal" --out "$cal" > /dev/null
echo "$cal"
