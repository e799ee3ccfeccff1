#!/usr/bin/env bash
# Makes the example road profiles of tests/data (no measured profile can be downloaded on the
# machines this project is built on): run from the repository root after `cargo build`.
#   sinusoid_8m.csv        a sinusoid, 5 mm amplitude, 8 m wavelength, 1000 m every 0.1 m
#   synthetic_grade_c.csv  beamride's grade C road (seed 2, band 0.011..2.83 cycles/m, one
#                          909 m period), every 4th grid point, in mm to the micrometre
#   joint_and_pothole.csv  beamride's grade A road (seed 3) with a 12 mm bridge-deck step up at
#                          150 m and down at 175 m (each over 0.1 m) and a 40 mm deep, 0.8 m
#                          long (1 − cos) pothole at 300 m, 500 m every 0.05 m
set -euo pipefail
beamride=${BEAMRIDE:-target/debug/beamride}
out=tests/data
awk 'BEGIN { print "# beamride example: sinusoid, 5 mm amplitude, 8 m wavelength";
             print "distance_m,elevation_mm";
             pi = atan2(0, -1);
             for (i = 0; i <= 10000; i++) printf "%.1f,%.4f\n", i / 10, 5 * sin(2 * pi * i / 80) }' \
    > "$out/sinusoid_8m.csv"
tmp=$(mktemp)
"$beamride" road --grade C --seed 2 --length 0 --out "$tmp" > /dev/null
awk -F, 'BEGIN { print "# beamride example: synthetic ISO 8608 grade C road, seed 2, band 0.011..2.83 cycles/m";
                 print "distance_m,elevation_mm" }
         NR > 1 && (NR - 2) % 4 == 0 { printf "%.6f,%.3f\n", $1, 1000 * $2 }' "$tmp" \
    > "$out/synthetic_grade_c.csv"
"$beamride" road --grade A --seed 3 --length 0 --out "$tmp" > /dev/null
# The grade A road on its own grid, interpolated linearly onto 0.05 m, plus the joint and the
# pothole.
awk -F, 'BEGIN { pi = atan2(0, -1) }
         NR > 1 { n++; x[n] = $1; z[n] = $2 }
         END {
           print "# beamride example: grade A road (seed 3), bridge-deck joints at 150 m and 175 m, pothole at 300 m";
           print "distance [m],elevation [mm]";
           j = 1;
           for (i = 0; i <= 10000; i++) {
             s = i * 0.05;
             while (x[j + 1] < s) j++;
             h = z[j] + (s - x[j]) / (x[j + 1] - x[j]) * (z[j + 1] - z[j]);
             step = 0.012 * (s < 150 ? 0 : (s < 150.1 ? (s - 150) / 0.1 : 1));
             step -= 0.012 * (s < 175 ? 0 : (s < 175.1 ? (s - 175) / 0.1 : 1));
             pot = (s > 300 && s < 300.8) ? -0.02 * (1 - cos(2 * pi * (s - 300) / 0.8)) : 0;
             printf "%.2f,%.3f\n", s, 1000 * (h + step + pot);
           }
         }' "$tmp" > "$out/joint_and_pothole.csv"
rm -f "$tmp"
