#!/usr/bin/env bash
# Every test of bevelforge, from a fresh clone, in two tiers.
#
#   tools/test.sh            # fast tier, then the slow suites
#   tools/test.sh --quick    # the fast tier only (under 5 minutes on 2 cores)
#
# Fast tier, in order, each timed: cargo fmt --check; clippy -D warnings on
# every target; the unit tests and the integration tests that need neither
# CalculiX nor the OpenCascade venv (the CLI, every command, layering, the
# outputs guard, the README); then the hostile-input corpus on its own (it
# runs two cases at a time against a 10 s hang limit, so it gets the cores);
# the doc tests; the relative links of the README and the book
# (tools/check_links.py; tools/book.sh builds the HTML with mdBook).
#
# Slow tier: the exchange and interop suites (OpenCascade, lib3mf, trimesh
# in the venv tools/ensure_venv.sh makes once, before they start) and the
# Python package's pytest suites (tools/python_test.sh, in venvs of their
# own: cadquery 2.8, build123d 0.13) run side by side;
# then the FE suite (tests/it/fe.rs and src/fe's unit tests: CalculiX)
# alone, since ccx wants both cores. CI (Debian, root) installs ccx when it
# is missing, so the README's two commands stay two.
#
# Exits non-zero if any step of any tier fails (every background suite's
# status is collected with `wait PID`); the time of each step is printed.
set -euo pipefail
cd "$(dirname "${BASH_SOURCE[0]}")/.."

QUICK=0
for a in "$@"; do
    case "$a" in
        --quick) QUICK=1 ;;
        *) echo "tools/test.sh: unknown option $a (use --quick or nothing)" >&2; exit 2 ;;
    esac
done

CARGO=(cargo)
TEST=(cargo test --release --locked)
# The suites the fast tier leaves to the slow one (module paths in tests/it).
SLOW_SKIP=(--skip fe:: --skip exchange:: --skip interop:: --skip hostile_corpus::)
LOGS=target/test-logs
mkdir -p "$LOGS"

timed() { # NAME COMMAND...: runs COMMAND, prints its time
    local name=$1 start=$SECONDS
    shift
    echo "== $name"
    if "$@"; then
        echo "== $name: ok in $((SECONDS - start)) s"
    else
        local rc=$?
        echo "== $name: FAILED (exit $rc) after $((SECONDS - start)) s"
        return "$rc"
    fi
}

if ! command -v ccx >/dev/null 2>&1 && [ "$(id -u)" = 0 ]; then
    timed "install calculix-ccx" bash -c '(apt-get update && apt-get install -y calculix-ccx) >/dev/null'
fi

tier_start=$SECONDS
timed "fmt" "${CARGO[@]}" fmt --check
timed "clippy" "${CARGO[@]}" clippy --release --locked --all-targets -- -D warnings
timed "unit tests (without FE)" "${TEST[@]}" --lib --bins -- --skip fe::
timed "integration tests (without FE, exchange, interop)" "${TEST[@]}" --test it -- "${SLOW_SKIP[@]}"
timed "hostile-input corpus" "${TEST[@]}" --test it -- hostile_corpus::
timed "doc tests" "${TEST[@]}" --doc
timed "book links" python3 tools/check_links.py
echo "== fast tier: ok in $((SECONDS - tier_start)) s"
[ "$QUICK" = 1 ] && exit 0

tier_start=$SECONDS
# The venv once, before the suites that share it start.
timed "interop venv" bash -c 'tools/ensure_venv.sh >/dev/null'
# The test binary once (built by the fast tier already; a no-op then), so the parallel runs below do not build it twice.
timed "build the integration tests" "${TEST[@]}" --test it --no-run

run_bg() { # NAME COMMAND...: in the background, output in $LOGS/NAME.log
    local name=$1
    shift
    ( timed "$name" "$@" ) >"$LOGS/$name.log" 2>&1 &
    PIDS+=("$!")
    NAMES+=("$name")
}
PIDS=()
NAMES=()
run_bg exchange "${TEST[@]}" --test it -- exchange::
run_bg interop "${TEST[@]}" --test it -- interop::
run_bg python tools/python_test.sh
# The cluster scripts (tools/cluster/) on a single-node Slurm started here;
# it prints `SKIP slurm test: WHY` where it cannot (not root, no apt).
run_bg slurm tools/cluster/slurm_test.sh
failed=0
for i in "${!PIDS[@]}"; do
    if ! wait "${PIDS[$i]}"; then
        failed=1
    fi
    cat "$LOGS/${NAMES[$i]}.log" | grep -E '^(== |test result|failures:|---- )' || true
done
if [ "$failed" != 0 ]; then
    echo "== a slow suite failed; its log is in $LOGS/" >&2
    for n in "${NAMES[@]}"; do tail -n 40 "$LOGS/$n.log" >&2; done
    exit 1
fi
# FE last and alone: ccx runs on both cores.
timed "FE (integration)" "${TEST[@]}" --test it -- fe::
timed "FE (unit)" "${TEST[@]}" --lib -- fe::
echo "== slow tier: ok in $((SECONDS - tier_start)) s"
