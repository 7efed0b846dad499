#!/bin/bash
# The commands on inputs that give no event or are cut (issue 18): run,
# golden, inspect and convert exit 1 naming the input, and 0 with
# --allow-short; inspect of a cut AEDAT 2.0 file counts the events before
# the cut and lists the cut as an anomaly. Usage: VP SHARED_DIR
set -u
vp=$1
shared=$2
dir=$(mktemp -d)
trap 'rm -rf "$dir"' EXIT
fail() {
  echo "FAIL: $*"
  exit 1
}
printf 't_us,x,y,p\n' > "$dir/empty.csv"
for cmd in "run -q -i $dir/empty.csv" "golden --input $dir/empty.csv" "inspect $dir/empty.csv" \
           "convert $dir/empty.csv $dir/out.csv"; do
  $vp $cmd > "$dir/out" 2> "$dir/err"
  rc=$?
  [ $rc = 1 ] || fail "$cmd: exit $rc, expected 1"
  grep -q "empty.csv: no event read (nothing skipped) (--allow-short accepts it)" "$dir/err" ||
    fail "$cmd: $(cat "$dir/err")"
  $vp $cmd --allow-short > /dev/null 2> "$dir/err" || fail "$cmd --allow-short: $(cat "$dir/err")"
done
$vp convert "$shared/data/davis346-sample.aedat4" "$dir/s.aedat" --format aedat2 2> /dev/null || fail "convert"
# A window that stops reading early is not a short input (demo01 declares 319,512 events).
$vp convert "$shared/data/davis346-emlb-demo01.aedat4" "$dir/w.csv" --to 0.01 2> "$dir/err" ||
  fail "convert --to: $(cat "$dir/err")"
$vp run -q -i "$shared/data/davis346-emlb-demo01.aedat4" --to 10000 2> "$dir/err" || fail "run --to: $(cat "$dir/err")"
size=$(stat -c %s "$dir/s.aedat")
head -c $((size - 6676 * 8 + 3350 * 8 + 5)) "$dir/s.aedat" > "$dir/cut.aedat"
$vp inspect "$dir/cut.aedat" > "$dir/out" 2>&1
rc=$?
[ $rc = 1 ] || fail "inspect of the cut file: exit $rc, expected 1"
grep -q "^events:     3350 " "$dir/out" || fail "inspect of the cut file: $(cat "$dir/out")"
grep -q "reading stopped after 3350 events: .*truncated: the last record has 5 of its 8 bytes" "$dir/out" ||
  fail "inspect of the cut file: $(cat "$dir/out")"
# A file spanning more than a replay holds (208 days): inspect refuses what
# run refuses, with the same reason.
printf 't_us,x,y,p\n0,1,1,1\n18000000000001,2,2,1\n' > "$dir/long.csv"
for cmd in "inspect $dir/long.csv --width 346 --height 260" "run -q -i $dir/long.csv --width 346 --height 260"; do
  $vp $cmd > "$dir/out" 2> "$dir/err"
  rc=$?
  [ $rc = 1 ] || fail "$cmd: exit $rc, expected 1: $(cat "$dir/err")"
  grep -q "timestamp 18000000000001 us after the first event is beyond the 18000000000000 us (208 days) a replay can hold" \
    "$dir/err" || fail "$cmd: $(cat "$dir/err")"
done
printf 't_us,x,y,p\n5,1,1,1\n18000000000005,2,2,1\n' > "$dir/edge.csv"
$vp inspect "$dir/edge.csv" --width 346 --height 260 > /dev/null 2> "$dir/err" || fail "inspect at the limit: $(cat "$dir/err")"
echo "ok"
