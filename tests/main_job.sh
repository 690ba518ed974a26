#!/usr/bin/env bash
# The main job of tests/setup.sh run. Usage: tests/main_job.sh BUILD_DIR
#
# Until the SPH drivers exist, it lists what the build produced.
set -euo pipefail
build_dir=${1:?usage: tests/main_job.sh BUILD_DIR}

echo "bgrid built in $build_dir:"
find "$build_dir" -type f \( -perm -u+x -o -name '*.a' -o -name '*.so' -o -name '*.mod' \) \
  ! -path '*/CMakeFiles/*' -printf '  %P\n' | sort
