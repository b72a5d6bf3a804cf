#!/usr/bin/env bash
# Installs what is missing (with Slurm and munge), builds, and runs the Slurm end-to-end test:
# a one-node cluster on this machine, the golden grid as a job array, a SIGTERM + requeue
# (tests/slurm/run.sh; needs root). About 3 minutes after the build.
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
RLX_WITH_SLURM=1 "$root/scripts/install-deps.sh"
"$root/scripts/build.sh"
exec "$root/tests/slurm/run.sh"
