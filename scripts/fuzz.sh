#!/bin/sh
# Runs the cargo-fuzz targets one after another, each for SECONDS
# (default 600), and prints what libFuzzer measured: executions, exec/s,
# coverage (cov, ft), corpus size, peak RSS and the crash/timeout/OOM
# artifacts the run left. The summary is also appended to
# fuzz/logs/summary.tsv. Not part of CI. See fuzz/README.md.
#
#   scripts/fuzz.sh [SECONDS] [TARGET…]
#
# Environment: FUZZ_SANITIZER (default address; `none` if the ASan build
# fails), FUZZ_NICE (default 10), FUZZ_JOBS_ARGS (extra libFuzzer flags).
# Stable Rust: cargo fuzz needs RUSTC_BOOTSTRAP=1, set here.
set -u
secs=${1:-600}
[ $# -gt 0 ] && shift
targets=${*:-"xml_roundtrip readers_agree urdf_read tendon_analysis xacro_expr xacro_expand mjcf_write"}
root=$(cd "$(dirname "$0")/.." && pwd)
fuzz="$root/fuzz"
san=${FUZZ_SANITIZER:-address}
nice_level=${FUZZ_NICE:-10}
mkdir -p "$fuzz/logs"
summary="$fuzz/logs/summary.tsv"
[ -f "$summary" ] || printf 'date\ttarget\tseconds\texecs\texec/s\tcov\tft\tcorpus\tpeak_rss_mb\tnew_artifacts\n' >"$summary"

dict_for() {
    case $1 in
    xacro_expr | xacro_expand) echo "$fuzz/dict/xacro.dict" ;;
    mjcf_write) echo "" ;;
    *) echo "$fuzz/dict/urdf.dict" ;;
    esac
}

# readers_agree reads the same files as urdf_read: it shares its seeds.
seeds_for() {
    case $1 in
    readers_agree) echo "seeds/urdf_read" ;;
    *) echo "seeds/$1" ;;
    esac
}

# readers_agree starts a thread for each split. std's scope waits for the
# thread's closure, not for the thread to run its thread-local destructors,
# so LeakSanitizer's check after each input can see glibc's 32-byte list
# node of those destructors (`__cxa_thread_atexit_impl`) still held.
extra_for() {
    case $1 in
    readers_agree) echo "-detect_leaks=0" ;;
    *) echo "" ;;
    esac
}

cd "$fuzz" || exit 2
export RUSTC_BOOTSTRAP=1
status=0
for t in $targets; do
    mkdir -p "corpus/$t" "artifacts/$t"
    before=$(ls "artifacts/$t" | wc -l)
    log="logs/$t-$(date +%Y%m%dT%H%M%S).log"
    dict=$(dict_for "$t")
    set -- -max_total_time="$secs" -rss_limit_mb=2048 -timeout=10 -print_final_stats=1
    [ -n "$dict" ] && set -- "$@" -dict="$dict"
    extra=$(extra_for "$t")
    [ -n "$extra" ] && set -- "$@" "$extra"
    echo "== $t: ${secs}s, log $fuzz/$log"
    t0=$(date +%s)
    # shellcheck disable=SC2086
    nice -n "$nice_level" cargo fuzz run -s "$san" -O "$t" "corpus/$t" "$(seeds_for "$t")" -- "$@" ${FUZZ_JOBS_ARGS:-} >"$log" 2>&1
    rc=$?
    wall=$(($(date +%s) - t0))
    after=$(ls "artifacts/$t" | wc -l)
    new=$((after - before))
    # The last status line (`#N DONE cov: … ft: … corp: N/… exec/s: … rss: …`).
    last=$(grep -aE '^#[0-9]+' "$log" | tail -n 1)
    execs=$(sed -n 's/^stat::number_of_executed_units: *//p' "$log" | tail -n 1)
    eps=$(sed -n 's/^stat::average_exec_per_sec: *//p' "$log" | tail -n 1)
    rss=$(sed -n 's/^stat::peak_rss_mb: *//p' "$log" | tail -n 1)
    cov=$(echo "$last" | sed -n 's/.* cov: \([0-9]*\).*/\1/p')
    ft=$(echo "$last" | sed -n 's/.* ft: \([0-9]*\).*/\1/p')
    corp=$(echo "$last" | sed -n 's/.* corp: \([0-9]*\).*/\1/p')
    done_in=$(sed -n 's/^Done \([0-9]*\) runs in \([0-9]*\) second.*/\2/p' "$log" | tail -n 1)
    # `Done … in S seconds` only when the run was not stopped by a finding.
    printf '   execs %s  exec/s %s  cov %s  ft %s  corpus %s  peak RSS %s MB  fuzzing %ss (wall %ss with the build)  exit %s\n' \
        "${execs:-?}" "${eps:-?}" "${cov:-?}" "${ft:-?}" "${corp:-?}" "${rss:-?}" "${done_in:-?}" "$wall" "$rc"
    if [ "$new" -gt 0 ] || [ "$rc" -ne 0 ]; then
        status=1
        echo "   NEW ARTIFACTS ($new):"
        ls -t "artifacts/$t" | head -n "$new" | sed "s|^|     artifacts/$t/|"
        grep -aE 'ERROR: libFuzzer|panicked at|SUMMARY: ' "$log" | head -n 5 | sed 's/^/     /'
    fi
    printf '%s\t%s\t%s\t%s\t%s\t%s\t%s\t%s\t%s\t%s\n' "$(date +%F.%T)" "$t" "${done_in:-stopped}" \
        "${execs:-}" "${eps:-}" "${cov:-}" "${ft:-}" "${corp:-}" "${rss:-}" "$new" >>"$summary"
done
exit $status
