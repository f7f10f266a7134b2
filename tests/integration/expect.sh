#!/usr/bin/env bash
# expect.sh CODE REGEX [--not REGEX] -- COMMAND [ARGS...]
# Runs COMMAND, and passes if it exits with CODE and its combined output
# matches the extended regular expression REGEX (and not the --not one).
set -u
code=$1; pattern=$2; shift 2
unwanted=""
if [ "$1" = "--not" ]; then unwanted=$2; shift 2; fi
[ "$1" = "--" ] && shift
out=$("$@" 2>&1); rc=$?
printf '%s\n' "$out"
if [ "$rc" -ne "$code" ]; then echo "expect.sh: exit code $rc, expected $code" >&2; exit 1; fi
# Lines are joined with spaces so one pattern can span several messages.
flat=$(printf '%s' "$out" | tr '\n' ' ')
if ! printf '%s\n' "$flat" | grep -Eq -- "$pattern"; then echo "expect.sh: output does not match: $pattern" >&2; exit 1; fi
if [ -n "$unwanted" ] && printf '%s\n' "$flat" | grep -Eq -- "$unwanted"; then
  echo "expect.sh: output matches the unwanted: $unwanted" >&2; exit 1
fi
exit 0
