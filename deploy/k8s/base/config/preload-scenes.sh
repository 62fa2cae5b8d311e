#!/bin/sh
# postStart hook: waits for the server to answer, then stores every scene in /etc/gitstar-scenes so that the
# first plans against them skip the upload. Scenes are content-addressed; `gitstar scene list` shows their ids.
# The scenes are a ConfigMap of their own, mounted beside (not inside) this one: a mount point inside a
# read-only ConfigMap volume cannot be created.
set -eu
tries=0
until gitstar health --timeout 2 >/dev/null 2>&1; do
  tries=$((tries + 1))
  [ "$tries" -lt 120 ] || { echo "preload: server not serving after 60 s" >&2; exit 1; }
  sleep 0.5
done
for scene in /etc/gitstar-scenes/*; do
  [ -e "$scene" ] || continue
  gitstar scene put "$scene"
done
