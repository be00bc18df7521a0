#!/usr/bin/env bash
# The Slurm farm end to end, on a real single-node Slurm (tools/farm/slurm-local) bound to
# 127.0.0.1: a 24-frame timeline at 64x36 as a 4-task array plus the encode job; one task's
# renderer is killed (SIGKILL) mid-render and the driver must retry it to a complete set,
# bit-identical to a single-process render; teardown must leave no process behind.
#   tests/farm/slurm_render_test.sh SOURCE_DIR FRACALEIDO_BINARY
set -euo pipefail
source_dir=$(realpath "$1")
renderer=$(realpath "$2")
timeline=$source_dir/tests/farm/fixtures/farm-24.yaml

work=$(mktemp -d)
state=$work/slurm
chmod 755 "$work"
cleanup() {
  "$source_dir/tools/farm/slurm-local" down "$state" > /dev/null 2>&1 || true
  rm -rf "$work"
}
trap cleanup EXIT
check() { if ! eval "$1"; then echo "FAILED: $2" >&2; exit 1; fi; }

"$source_dir/tools/farm/slurm-local" up "$state"
source "$state/env.sh"

# Reference: the same frames from one process.
mkdir -p "$work/reference" "$work/farm"
elapsed() { awk -v a="$1" -v b="$EPOCHREALTIME" 'BEGIN { printf "%.1f", b - a }'; }
start=$EPOCHREALTIME
"$renderer" render "$timeline" -o "$work/reference/f_####.png" > /dev/null
single=$(elapsed "$start")

# The renderer as the farm runs it, except for the first run of chunk 1 (frames 6-11): that
# one is a node dying mid-chunk. It renders frames 6-8 only (so 9-11 are missing for sure,
# however fast the machine) and its renderer is killed with SIGKILL as soon as frame 6 is
# done, in the middle of frame 7 or 8.
cat > "$work/renderer" <<WRAPPER
#!/usr/bin/env bash
if [ "\${SLURM_ARRAY_TASK_ID:-}" = 1 ] && mkdir "$work/killed-once" 2> /dev/null; then
  "$renderer" render "\$2" -o "\$4" --frames 6-8 --resume > "$work/killed.log" 2>&1 &
  pid=\$!
  until grep -q "frame 6 done" "$work/killed.log" 2> /dev/null; do kill -0 \$pid 2> /dev/null || break; sleep 0.005; done
  kill -9 \$pid
  wait \$pid
  exit 137
fi
exec "$renderer" "\$@"
WRAPPER
chmod +x "$work/renderer"

start=$EPOCHREALTIME
status=0
"$source_dir/tools/farm/slurm-render" "$timeline" -o "$work/farm/f_####.png" --chunk-size 6 --retries 2 \
  --renderer "$work/renderer" --video "$work/farm/film.mp4" > "$work/driver.log" 2>&1 || status=$?
farm=$(elapsed "$start")
cat "$work/driver.log"

check '[ "$status" -eq 0 ]' "the driver exited $status"
check '[ -d "$work/killed-once" ]' "the chunk-1 task never ran"
check 'grep -q "task 1: FAILED" "$work/driver.log"' "Slurm did not see the killed task fail"
check 'grep -q "attempt 2" "$work/driver.log"' "the driver did not retry the killed chunk"
check '[ "$(ls "$work/farm"/f_*.png | wc -l)" -eq 24 ]' "expected 24 frames"
check '[ -z "$(ls "$work/farm" | grep tmp- || true)" ]' "a temporary file was left behind"
for f in "$work/reference"/f_*.png; do
  check 'cmp -s "$f" "$work/farm/$(basename "$f")"' "$(basename "$f") differs from the single-process render"
done
check '[ -s "$work/farm/film.mp4" ]' "the encode job wrote no video"
frames=$(ffprobe -v error -count_frames -select_streams v:0 -show_entries stream=nb_read_frames -of csv=p=0 \
  "$work/farm/film.mp4")
check '[ "$frames" -eq 24 ]' "the video has $frames frames, not 24"

"$source_dir/tools/farm/slurm-local" down "$state"
# The daemons take a moment to exit after `down`: wait for them (at most 30 s), not a fixed time.
for _ in $(seq 300); do pgrep -f -- "$state" > /dev/null || break; sleep 0.1; done
leftover=$(pgrep -f -- "$state" || true)
check '[ -z "$leftover" ]' "processes left behind: $leftover"
echo "farm render of 24 frames: ${farm} s (4 tasks, one killed and retried); single process: ${single} s"
echo "PASSED"
