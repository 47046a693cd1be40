#!/usr/bin/env bash
# Runs formsim's libFuzzer harnesses (tests/fuzz, docs/testing.md "Fuzzing").
#
#   scripts/fuzz.sh [--ci] [--strict] [--runs N] [SECONDS] [HARNESS...]
#
# SECONDS per harness (default 600); --runs N ends a harness after N inputs if that comes first;
# HARNESS names without the fuzz_ prefix (default: all of scenario experiment set map h5 journal).
# Builds build/fuzz (scripts/build.sh fuzz), makes the seed corpora in build/fuzz/seeds/<harness>
# from the shipped files, and fuzzes into build/fuzz/corpus/<harness> (kept between runs, never in
# git). A crash, hang (> 10 s for one
# input), leak or blow-up (> 2 GB, or one allocation > 1 GB) stops the harness; its input is
# saved as build/fuzz/findings/<harness>-crash-<sha1> (or -timeout-, -oom-, -leak-) with the
# stack beside it (.txt), and the script exits 1 after running the rest.
#
# --ci: what scripts/test.sh runs on every push. The h5 harness then only replays its seeds and
#       corpus instead of mutating: libhdf5 1.10.8 itself crashes on some corrupted files, and
#       telling its crashes from formsim's by the stack is not reliable enough to fail CI on.
#       Outside --ci the h5 harness runs in fork mode, going on after each crash; every crash is
#       saved and classified as "libhdf5" (the faulting frame is inside libhdf5) or "formsim".
# --strict: an exception other than ConfigError escaping a reader (exit 1 on the command line,
#       "not the input's fault") is a finding too (FORMSIM_FUZZ_STRICT=1).
set -euo pipefail
top=$(cd "$(dirname "$0")/.." && pwd)
ci=0
strict=0
runs=
while [ $# -gt 0 ]; do
  case "$1" in
    --ci) ci=1; shift ;;
    --strict) strict=1; shift ;;
    --runs)
      [[ "${2:-}" =~ ^[1-9][0-9]*$ ]] || { echo "fuzz: --runs takes a positive count" >&2; exit 2; }
      runs=$2; shift 2 ;;
    -h|--help) sed -n '2,21p' "$0"; exit 0 ;;
    *) break ;;
  esac
done
seconds=600
if [ $# -gt 0 ] && [[ "$1" =~ ^[0-9]+$ ]]; then seconds=$1; shift; fi
all=(scenario experiment set map h5 journal)
harnesses=("$@")
[ ${#harnesses[@]} -eq 0 ] && harnesses=("${all[@]}")
for h in "${harnesses[@]}"; do
  case " ${all[*]} " in *" $h "*) ;; *) echo "fuzz: unknown harness '$h' (${all[*]})" >&2; exit 2 ;; esac
done

"$top/scripts/build.sh" fuzz
tree=$top/build/fuzz
bin=$tree/tests/fuzz
mkdir -p "$tree/findings"
# The harnesses write every input to a file (and the journal's is fsync'd): in memory when
# /dev/shm is there, that is several times faster than on disk.
scratch=$tree/tmp
[ -d /dev/shm ] && [ -w /dev/shm ] && scratch=/dev/shm/formsim-fuzz-$(id -u)-$$
mkdir -p "$scratch"
trap 'rm -rf "$scratch"' EXIT
export TMPDIR=$scratch
# While fuzzing, ASan records no allocation stacks (malloc_context_size=0) and keeps a smaller
# quarantine: unwinding the stack at every malloc and free was a third of a harness's time. A
# finding is replayed below with full stacks, which is where they are read.
fuzz_asan=detect_leaks=1:abort_on_error=0:allocator_may_return_null=0
export ASAN_OPTIONS=$fuzz_asan:malloc_context_size=0:quarantine_size_mb=16
export UBSAN_OPTIONS=print_stacktrace=1:halt_on_error=1
[ "$strict" = 1 ] && export FORMSIM_FUZZ_STRICT=1

# Seeds: formsim's own writers (fuzz_prepare) for the file harnesses and the dictionaries, the
# shipped and invalid files for the others. Remade on every run; cheap next to the fuzzing.
seeds=$tree/seeds
rm -rf "$seeds"
mkdir -p "$seeds"
mapfile -t yamls < <(cd "$top" && find scenarios experiments tests/data -name '*.yaml' | sort)
(cd "$top" && "$bin/fuzz_prepare" "$tree/prepared" "${yamls[@]}")
/usr/bin/python3 "$top/tests/fuzz/make_seeds.py" "$top" "$seeds"
cp -r "$tree/prepared/seeds/h5" "$tree/prepared/seeds/journal" "$seeds/"

declare -A dict=([scenario]=yaml [experiment]=yaml [set]=set [map]=map)
declare -A max_len=([scenario]=8192 [experiment]=8192 [set]=2048 [map]=65536 [h5]=262144
                    [journal]=16384)

status=0
summary=()
for h in "${harnesses[@]}"; do
  corpus=$tree/corpus/$h
  mkdir -p "$corpus"
  log=$tree/findings/fuzz_$h.log
  args=(-timeout=10 -rss_limit_mb=2048 -malloc_limit_mb=1024 -max_len="${max_len[$h]}"
        -print_final_stats=1 -print_funcs=0 -artifact_prefix="$tree/findings/$h-" -close_fd_mask=1)
  [ -n "${dict[$h]:-}" ] && args+=(-dict="$tree/prepared/dict/${dict[$h]}.dict")
  mode=fuzz
  if [ "$h" = h5 ] && [ "$ci" = 1 ]; then
    mode=replay
    args+=(-runs=0)
  elif [ "$h" = h5 ]; then
    mode=fork
    args+=(-fork=1 -ignore_crashes=1 -ignore_timeouts=1 -ignore_ooms=1 -max_total_time="$seconds")
  else
    args+=(-max_total_time="$seconds")
    [ -n "$runs" ] && args+=(-runs="$runs")
  fi
  echo "fuzz: $h ($mode, ${seconds}s) -> $log" >&2
  start=$(date +%s)
  rc=0
  nice -n 5 "$bin/fuzz_$h" "${args[@]}" "$corpus" "$seeds/$h" >"$log" 2>&1 || rc=$?
  took=$(( $(date +%s) - start ))
  execs=$(grep -o 'stat::number_of_executed_units: [0-9]*' "$log" | tail -1 | grep -o '[0-9]*$' || true)
  if [ -z "$execs" ]; then
    # Fork mode prints no final stats: the last status line's count.
    execs=$(grep -o '^#[0-9]*' "$log" | tail -1 | tr -d '#' || true)
  fi
  result=ok
  if [ "$rc" -ne 0 ]; then result="FAILED (rc $rc)"; status=1; fi
  # Each new artifact gets its stack beside it, replayed, with the classification.
  for a in "$tree/findings/$h"-*; do
    case "$a" in *.txt|*.log) continue ;; esac
    [ -f "$a" ] && [ ! -f "$a.txt" ] || continue
    ASAN_OPTIONS=$fuzz_asan "$bin/fuzz_$h" -runs=1 -timeout=10 -rss_limit_mb=2048 \
      -malloc_limit_mb=1024 "$a" >"$a.txt" 2>&1 || true
    # The first frame of the first stack that is neither the sanitizers', libFuzzer's nor the C
    # and C++ runtime's (malloc, memcpy, signal delivery) says whose code faulted.
    first=$(grep -E '^ *#[0-9]+ ' "$a.txt" |
      grep -vE '__interceptor_|__asan|__sanitizer|__ubsan|fuzzer::|libc\.so|libstdc\+\+|libgcc_s| in (malloc|calloc|realloc|free|operator new|operator delete)' |
      head -1 || true)
    # libhdf5 is linked statically, so its frames are named by function: every one of its
    # functions, public or internal, starts with H5 (formsim's own never do).
    case "$first" in
      *libhdf5*|*" in H5"*) cls=libhdf5 ;;
      "") cls="unknown (no stack: see the log)" ;;
      *) cls=formsim ;;
    esac
    echo "classification: $cls" >>"$a.txt"
    echo "fuzz: $h finding $(basename "$a") ($cls): $first" >&2
    [ "$mode" = fork ] && [ "$cls" = formsim ] && status=1
  done
  summary+=("$(printf '%-10s %-6s %6ss %10s execs %6s corpus  %s' "$h" "$mode" "$took" \
    "${execs:-?}" "$(ls "$corpus" | wc -l)" "$result")")
done
printf 'fuzz: %s\n' "${summary[@]}" >&2
exit "$status"
