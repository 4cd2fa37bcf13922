#!/usr/bin/env bash
# Generates the C++ headers of the message packages in tools/ros/msg/ with Debian's ROS 1 generators
# (python3-genmsg, python3-gencpp, libactionlib-msgs-dev's genaction.py): the build runs it, nothing is checked in.
# usage: generate_messages.sh MSG_ROOT OUT_DIR   (headers land in OUT_DIR/<package>/<Name>.h)
set -euo pipefail
# Debian's python3 (the generators are installed for it, not for another python3 earlier on PATH).
python=${ARTIPLAN_ROS_PYTHON:-/usr/bin/python3}
msg_root=$1
out=$2
work="$out/.msg"
rm -rf "$work"
mkdir -p "$work"
includes=()
for share in std_msgs geometry_msgs trajectory_msgs actionlib_msgs sensor_msgs; do
  includes+=("-I$share:/usr/share/$share/msg")
done
for dir in "$msg_root"/*/; do
  pkg=$(basename "$dir")
  mkdir -p "$work/$pkg"
  cp "$dir"/*.msg "$work/$pkg/" 2>/dev/null || true
  for action in "$dir"/*.action; do
    [ -e "$action" ] || continue
    "$python" /usr/lib/actionlib_msgs/genaction.py "$action" -o "$work/$pkg"
  done
  includes+=("-I$pkg:$work/$pkg")
done
for dir in "$work"/*/; do
  pkg=$(basename "$dir")
  mkdir -p "$out/$pkg"
  for msg in "$dir"/*.msg; do
    "$python" /usr/lib/gencpp/gen_cpp.py "$msg" "${includes[@]}" -p "$pkg" -o "$out/$pkg" -e /usr/share/gencpp
  done
done
