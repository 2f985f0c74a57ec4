#!/usr/bin/env bash
#SBATCH --cpus-per-task=2
#
# Renders a dqanim scene on a Slurm cluster: a job array of shards (`dqanim render --shard auto`,
# every task a contiguous, balanced part of the frames, all writing into one folder), then a verify
# job that runs when every shard has succeeded (`--dependency=afterok:ARRAY`) and checks that the
# folder holds the whole render (`dqanim verify DIR SCENE`). Run it where you run sbatch:
#
#   render-array.sh [OPTIONS] SCENE DIR          submit the array and the verify job
#   render-array.sh --resume [OPTIONS] SCENE DIR after a lost or cancelled task: check DIR
#                                                (`dqanim verify`, no GL, under a second for
#                                                10^4 frames); if frames are missing, submit the
#                                                array again with `render --resume`: every task
#                                                keeps its good frames and renders the others
#
# Options (passed on to `dqanim render` and `dqanim verify` where they name the render):
#   -n, --shards N     array tasks (default 8): --array=0-(N-1)
#   --size WxH, --samples 1|4, --png fast|small   the render's options
#   -j, --jobs N       renderers per task (default: the task's CPUs, at most 4)
#   --force            replace frames of another render in DIR (render --force)
#   --sample K         the verify job also draws K frames again and compares their bytes
#   --max-running M    at most M tasks at once (--array=0-(N-1)%M)
#   --dqanim PATH      the dqanim the tasks run (default: `dqanim` on PATH here, made absolute)
#   --name NAME        job name (default dqanim-render; the verify job is NAME-verify)
#   --logs DIR         where the jobs' output goes (default: here): NAME-ARRAY_TASK.out,
#                      NAME-verify-JOB.out
#   --sbatch OPTION    an sbatch option for both jobs, e.g. --sbatch=--partition=render
#                      --sbatch=--time=02:00:00 (repeatable); SBATCH_* variables work too
#   --parsable         print only "ARRAY_JOB;VERIFY_JOB" (to chain more jobs)
#   --dry-run          print the sbatch commands instead of running them
#
# The `#SBATCH --cpus-per-task=2` above applies to both jobs (an --sbatch option overrides it).
# Every node needs the same dqanim build (the same GL gives the same bytes) and DIR on a file
# system they all share. A task that fails or is cancelled leaves only complete frames; the
# verify job then never runs (it is cancelled: DependencyNeverSatisfied), and `--resume` with the
# same options finishes the render. docs/clusters.md has the walk-through.
set -euo pipefail

prog="render-array.sh"
die() {
  printf '%s: %s\n' "$prog" "$*" >&2
  exit 2
}

usage() {
  sed -n '/^# Renders/,/^set -euo/p' "$0" | sed '$d; s/^# \{0,1\}//'
}

shards=8 size="" samples="" png="" jobs="" force="" sample="" max_running="" dqanim="" name=""
logs="" resume="" parsable="" dry_run="" task="" origin=""
sbatch_args=() positional=()
while [ $# -gt 0 ]; do
  arg="$1"
  shift
  value="" has_value=""
  if [[ "$arg" == --*=* ]]; then
    value="${arg#*=}" arg="${arg%%=*}" has_value=1
  fi
  case "$arg" in
    -n | --shards | --size | --samples | --png | -j | --jobs | --sample | --max-running | \
      --dqanim | --name | --logs | --sbatch | --task | --origin)
      if [ -z "$has_value" ]; then
        [ $# -ge 1 ] || die "$arg needs a value"
        value="$1"
        shift
      fi
      ;;
    *) [ -z "$has_value" ] || die "$arg takes no value" ;;
  esac
  case "$arg" in
    -h | --help) usage; exit 0 ;;
    -n | --shards) shards="$value" ;;
    --size) size="$value" ;;
    --samples) samples="$value" ;;
    --png) png="$value" ;;
    -j | --jobs) jobs="$value" ;;
    --sample) sample="$value" ;;
    --max-running) max_running="$value" ;;
    --dqanim) dqanim="$value" ;;
    --name) name="$value" ;;
    --logs) logs="$value" ;;
    --sbatch) sbatch_args+=("$value") ;;
    --task) task="$value" ;;    # internal: what a submitted job runs
    --origin) origin="$value" ;;  # internal: this script where it was submitted
    --force) force=1 ;;
    --resume) resume=1 ;;
    --parsable) parsable=1 ;;
    --dry-run) dry_run=1 ;;
    --) positional+=("$@"); break ;;
    -*) die "unknown option $arg (see --help)" ;;
    *) positional+=("$arg") ;;
  esac
done
[ ${#positional[@]} -eq 2 ] || die "expected SCENE and DIR, got ${#positional[@]} arguments (see --help)"
scene="${positional[0]}" dir="${positional[1]}"
[ "$scene" != "-" ] || die "SCENE - (standard input) cannot be read by the array's tasks: give a file"
whole_number() { [[ "$2" =~ ^[1-9][0-9]*$ ]] || die "$1: expected a whole number from 1, got '$2'"; }
whole_number --shards "$shards"
[ -z "$jobs" ] || whole_number --jobs "$jobs"
[ -z "$sample" ] || whole_number --sample "$sample"
[ -z "$max_running" ] || whole_number --max-running "$max_running"
[ -z "$force" ] || [ -z "$resume" ] || die "--force and --resume exclude each other"

# The options that name the render, for `dqanim render` and `dqanim verify` alike.
render_identity=()
[ -z "$size" ] || render_identity+=(--size "$size")
[ -z "$samples" ] || render_identity+=(--samples "$samples")
[ -z "$png" ] || render_identity+=(--png "$png")

# What a submitted job parses again (with absolute paths, see below).
task_options() {
  printf '%s\n' --shards "$shards" "${render_identity[@]}" --dqanim "$dqanim"
  [ -z "$jobs" ] || printf '%s\n' --jobs "$jobs"
  [ -z "$sample" ] || printf '%s\n' --sample "$sample"
}

case "$task" in
  render)
    # One array task: its shard from SLURM_ARRAY_TASK_ID (dqanim's log line says which).
    render_args=(render "$scene" -o "$dir" --shard auto "${render_identity[@]}")
    if [ -n "$jobs" ]; then
      render_args+=(-j "$jobs")
    elif [ -n "${SLURM_CPUS_PER_TASK:-}" ]; then
      render_args+=(-j "$((SLURM_CPUS_PER_TASK < 4 ? SLURM_CPUS_PER_TASK : 4))")
    fi
    [ -z "$resume" ] || render_args+=(--resume)
    [ -z "$force" ] || render_args+=(--force)
    exec "$dqanim" "${render_args[@]}"
    ;;
  verify)
    verify_args=(verify "$dir" "$scene" "${render_identity[@]}")
    [ -z "$sample" ] || verify_args+=(--sample "$sample")
    status=0
    "$dqanim" "${verify_args[@]}" || status=$?
    if [ "$status" -eq 1 ]; then
      mapfile -t again < <(task_options)
      echo "or resubmit the array for them with: $(printf '%q ' "$origin" --resume "${again[@]}" "$scene" "$dir")"
    fi
    exit "$status"
    ;;
  "") ;;
  *) die "--task: expected render or verify, got '$task'" ;;
esac

# Submitting, where sbatch runs: absolute paths, since the tasks run elsewhere.
command -v sbatch >/dev/null || [ -n "$dry_run" ] || die "sbatch is not on PATH: run this where you submit Slurm jobs"
if [ -z "$dqanim" ]; then
  dqanim="$(command -v dqanim)" || die "no dqanim on PATH: give --dqanim PATH"
fi
[ -f "$dqanim" ] && [ -x "$dqanim" ] || die "--dqanim $dqanim: not an executable file"
dqanim="$(realpath -- "$dqanim")"
[ -f "$scene" ] || die "$scene: no such scene file"
scene="$(realpath -- "$scene")"
dir="$(realpath -m -- "$dir")"
self="$(realpath -- "$0")"
name="${name:-dqanim-render}"
logs="$(realpath -m -- "${logs:-.}")"
mapfile -t options < <(task_options)
[ -z "$force" ] || options+=(--force)

if [ -n "$resume" ]; then
  # Resubmit only when something is missing: verify reads and hashes the frames, no GL.
  status=0
  "$dqanim" verify "$dir" "$scene" "${render_identity[@]}" --quiet >/dev/null 2>&1 || status=$?
  if [ "$status" -eq 0 ]; then
    [ -n "$parsable" ] || echo "$prog: $dir already holds the whole render; nothing submitted"
    exit 0
  fi
fi

array_command=(sbatch --parsable --array="0-$((shards - 1))${max_running:+%$max_running}"
               --job-name="$name" --output="$logs/%x-%A_%a.out" "${sbatch_args[@]}"
               "$self" --task render ${resume:+--resume} "${options[@]}" "$scene" "$dir")
# The verify job of array job $1. A failed or cancelled task makes `afterok` impossible: the
# verify job is then cancelled instead of waiting forever.
verify_command() {
  verify_command=(sbatch --parsable --dependency="afterok:$1" --kill-on-invalid-dep=yes
                  --job-name="$name-verify" --output="$logs/%x-%j.out" "${sbatch_args[@]}"
                  "$self" --task verify --origin "$self" "${options[@]}" "$scene" "$dir")
}
if [ -n "$dry_run" ]; then
  verify_command ARRAY_JOB
  printf '%q ' "${array_command[@]}"; echo
  printf '%q ' "${verify_command[@]}"; echo
  exit 0
fi
mkdir -p -- "$logs"
array_job="$("${array_command[@]}")"
array_job="${array_job%%;*}"  # --parsable prints JOB or JOB;CLUSTER
verify_command "$array_job"
verify_job="$("${verify_command[@]}")"
verify_job="${verify_job%%;*}"
if [ -n "$parsable" ]; then
  echo "$array_job;$verify_job"
else
  echo "$prog: job array $array_job: $shards shards of $scene into $dir${resume:+ (--resume)}"
  echo "$prog: verify job $verify_job runs when every shard has succeeded (afterok:$array_job)"
  echo "$prog: if a shard fails, the verify job is cancelled; then run this again with --resume"
fi
