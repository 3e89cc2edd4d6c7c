# SPDX-License-Identifier: Apache-2.0
# Sourced by the shell tests: the rule of tests/check_support.py for a missing reference.
#   missing MESSAGE   skip the test (exit 77), or fail it (exit 1) in strict mode
# Strict mode: RADIANCE_STRICT=1, or CI=true while RADIANCE_STRICT is unset.

radiance_strict() {
  local setting=${RADIANCE_STRICT:-}
  setting=${setting,,}
  if [ -n "$setting" ]; then
    case $setting in 0 | false | no | off) return 1 ;; *) return 0 ;; esac
  fi
  case ${CI:-} in 1 | [Tt][Rr][Uu][Ee] | [Yy][Ee][Ss]) return 0 ;; *) return 1 ;; esac
}

missing() {
  if radiance_strict; then
    echo "FAIL: missing reference (strict mode, CI/RADIANCE_STRICT): $*"
    exit 1
  fi
  echo "SKIP: $*"
  exit 77
}
