#!/usr/bin/env bash
# Long libFuzzer campaigns over every fuzz target of the clang fuzzing build (docs/testing.md,
# "Fuzzing"), one target at a time, one job:
#
#   scripts/fuzz-campaign.sh [-n RUNS] [-t SECONDS] [-b BUILD] [-o OUT] [-m MB] [TARGET...]
#   scripts/fuzz-campaign.sh -c [-b BUILD] [-o OUT]        # classify the findings kept in OUT
#
# TARGET: dicom metaimage nrrd vti nifti presets segments (default: all). Each target runs RUNS
# times (default 5) for SECONDS each (default 300) from its seeds (written afresh by the build's
# seed programs) plus the corpus the earlier runs grew (OUT/corpus/TARGET), with -fork=1 and
# -ignore_crashes/-ignore_timeouts/-ignore_ooms so that one run keeps going after a finding, a
# per-input timeout of 10 s and an RSS limit of MB (default 2048). Findings are kept as
# OUT/TARGET/crash-*, timeout-*, oom-*, leak-* (OUT defaults to BUILD/fuzz-findings); each run's
# log is OUT/logs/TARGET-RUN.log, and OUT/summary.md gets one table row per run (new findings,
# inputs run, coverage), ready to paste. The exit status is 1 when any run found something.
#
# -c re-runs every kept finding once (under timeout 60, the same -timeout and RSS limit) and prints
# one line per file: the sanitizer's or libFuzzer's summary and the first Lumen or VTK frame of
# the stack, the material for a classification in OUT/README.md.
set -u
here="$(cd "$(dirname "$0")/.." && pwd)"
runs=5
seconds=300
build="$here/build-fuzz"
out=""
rss=2048
classify=0
while getopts "n:t:b:o:m:ch" option; do
  case $option in
    n) runs=$OPTARG ;;
    t) seconds=$OPTARG ;;
    b) build=$(cd "$OPTARG" && pwd) ;;
    o) out=$OPTARG ;;
    m) rss=$OPTARG ;;
    c) classify=1 ;;
    *) sed -n '2,24p' "$0"; exit 2 ;;
  esac
done
shift $((OPTIND - 1))
[ -n "$out" ] || out="$build/fuzz-findings"
mkdir -p "$out/logs" "$out/corpus"
out=$(cd "$out" && pwd)
targets=("$@")
[ ${#targets[@]} -gt 0 ] || targets=(dicom metaimage nrrd vti nifti presets segments)
bin="$build/bin"
fuzz="$here/tests/Fuzz"
export LSAN_OPTIONS="suppressions=$fuzz/lsan.supp:print_suppressions=0"
export UBSAN_OPTIONS="print_stacktrace=1:halt_on_error=1"

# binary, max_len and dictionary of a target; seeds written into $2.
binary_of() {
  case $1 in
    dicom) echo lumenDICOMFuzzer ;; metaimage) echo lumenMetaImageFuzzer ;;
    nrrd) echo lumenNRRDFuzzer ;; vti) echo lumenVTIFuzzer ;; nifti) echo lumenNIfTIFuzzer ;;
    presets) echo lumenPresetFuzzer ;; segments) echo lumenSegmentTableFuzzer ;;
    *) return 1 ;;
  esac
}
max_len_of() {
  case $1 in dicom) echo 8192 ;; presets | segments) echo 65536 ;; *) echo 16384 ;; esac
}
dict_of() {
  case $1 in
    dicom) ;; presets | segments) echo "-dict=$fuzz/json.dict" ;; *) echo "-dict=$fuzz/$1.dict" ;;
  esac
}
write_seeds() {
  case $1 in
    dicom) "$bin/lumenDICOMFuzzSeeds" "$2" ;;
    presets | segments) "$bin/lumenFuzzSeeds" "$1" "$here/resources" "$2" ;;
    *) "$bin/lumenFuzzSeeds" "$1" "$2" ;;
  esac
}
# Input folders of processes that died (a crash leaves its lumen-fuzz-<pid> behind).
clean_inputs() {
  for d in /dev/shm/lumen-fuzz-* /tmp/lumen-fuzz-*; do
    [ -d "$d" ] || continue
    pid=${d##*-}
    kill -0 "$pid" 2>/dev/null || rm -rf "$d"
  done
}
findings_in() {
  n=0
  for f in "$1"/crash-* "$1"/timeout-* "$1"/oom-* "$1"/leak-*; do
    [ -f "$f" ] && n=$((n + 1))
  done
  echo $n
}

if [ $classify = 1 ]; then
  for target in "${targets[@]}"; do
    b=$(binary_of "$target") || { echo "unknown target $target" >&2; exit 2; }
    for f in "$out/$target"/crash-* "$out/$target"/timeout-* "$out/$target"/oom-* "$out/$target"/leak-*; do
      [ -f "$f" ] || continue
      log=$(timeout 60 "$bin/$b" -timeout=10 -rss_limit_mb="$rss" "$f" 2>&1)
      summary=$(printf '%s\n' "$log" | grep -m1 -E 'SUMMARY|ERROR: libFuzzer|lumen fuzz:' | cut -c1-160)
      frame=$(printf '%s\n' "$log" | grep -m1 -E '#[0-9]+ 0x[0-9a-f]+ in (lumen|vtk|Lumen|(anonymous namespace)::)' |
        sed -E 's/.* in //' | cut -c1-160)
      echo "$target/$(basename "$f"): ${summary:-no finding on re-run} | ${frame:-no Lumen/VTK frame}"
    done
  done
  exit 0
fi

summary="$out/summary.md"
if [ ! -f "$summary" ]; then
  {
    echo "| target | run | seconds | new findings (files) | inputs run | coverage | last status line |"
    echo "|---|---|---|---|---|---|---|"
  } >"$summary"
fi
status=0
for target in "${targets[@]}"; do
  b=$(binary_of "$target") || { echo "unknown target $target" >&2; exit 2; }
  [ -x "$bin/$b" ] || { echo "$bin/$b: not built (cmake --build --preset fuzz)" >&2; exit 2; }
  seeds="$out/corpus/$target-seeds"
  corpus="$out/corpus/$target"
  mkdir -p "$corpus" "$out/$target"
  write_seeds "$target" "$seeds" >/dev/null || { echo "$target: seeds failed" >&2; exit 1; }
  for run in $(seq 1 "$runs"); do
    before=$(findings_in "$out/$target")
    log="$out/logs/$target-$run.log"
    start=$(date +%s)
    # -dict is left unquoted on purpose: it is empty for the DICOM target.
    # shellcheck disable=SC2046
    # timeout: a job that hangs past libFuzzer's own -timeout (seen: a child deadlocked in
    # AddressSanitizer's SEGV report) ends with the run; the whole process group is killed.
    timeout -k 30 $((seconds + 120)) "$bin/$b" -fork=1 -ignore_crashes=1 -ignore_timeouts=1 -ignore_ooms=1 \
      -max_total_time="$seconds" -timeout=10 -rss_limit_mb="$rss" -max_len="$(max_len_of "$target")" \
      $(dict_of "$target") -close_fd_mask=3 -artifact_prefix="$out/$target/" \
      "$corpus" "$seeds" >"$log" 2>&1
    end=$(date +%s)
    clean_inputs
    after=$(findings_in "$out/$target")
    new=$((after - before))
    [ $new -eq 0 ] || status=1
    last=$(grep -E '^#[0-9]+' "$log" | tail -1)
    inputs=$(printf '%s' "$last" | sed -nE 's/^#([0-9]+).*/\1/p')
    cov=$(printf '%s' "$last" | sed -nE 's/.*cov: ([0-9]+).*/\1/p')
    echo "| $target | $run | $((end - start)) | $new | ${inputs:-?} | ${cov:-?} | ${last:0:90} |" >>"$summary"
    echo "$target run $run: $new new findings, ${inputs:-?} inputs, coverage ${cov:-?} ($log)"
  done
done
echo "summary: $summary"
exit $status
