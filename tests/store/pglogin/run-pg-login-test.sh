#!/bin/sh
# A configured PostgreSQL that refuses the login (a wrong password) or cannot be reached fails the
# store's PostgreSQL tests with the reason; it is never reported as skipped (issue 17).
# Usage: run-pg-login-test.sh STORE_TEST_BINARY
bin=$1
if [ -n "$MUSB_TEST_PG_URL" ]; then
  # The configured server with a wrong password (inserted where the URL has none).
  url=$(printf '%s' "$MUSB_TEST_PG_URL" | sed -E 's#^(postgresql://[^:/@]+):[^@]*@#\1:certainly-wrong@#')
  [ "$url" = "$MUSB_TEST_PG_URL" ] && url=$(printf '%s' "$MUSB_TEST_PG_URL" | sed -E 's#^(postgresql://[^:/@]+)@#\1:certainly-wrong@#')
  why="password authentication failed"
else
  # No server here: one configured on a loopback port nothing listens on.
  url="postgresql://musb:certainly-wrong@127.0.0.1:1/musb"
  why="127.0.0.1:1"
fi
out=$(MUSB_STORE_BACKEND=postgresql MUSB_TEST_PG_URL="$url" PGPASSWORD= "$bin" 2>&1)
rc=$?
if [ "$rc" -ne 1 ]; then
  printf 'FAIL: expected exit code 1 (failed) for %s, got %s:\n%s\n' "$url" "$rc" "$out"
  exit 1
fi
if ! printf '%s' "$out" | grep -q "FAIL: the PostgreSQL tests: MUSB_TEST_PG_URL names PostgreSQL" \
   || ! printf '%s' "$out" | grep -q "$why"; then
  printf 'FAIL: the failure does not give its reason (%s):\n%s\n' "$why" "$out"
  exit 1
fi
printf 'PASS: a configured server that cannot be used fails the run:\n%s\n' "$out"
