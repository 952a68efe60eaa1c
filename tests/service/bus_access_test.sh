#!/bin/sh
# Who may use the bus, and the services' privileges, as the units set them up. Run as root with
# throwaway users: RouDi runs as a service user (its socket and shared memory are for that user and
# group only, iceoryx's mode 660); a member of the group joins; an outsider is refused with a message
# naming the group; a lock file put in /tmp by the outsider is named when the service user then
# tries to start the bus. The service user, without any capability and with no_new_privs (as the
# units run it), gets SCHED_FIFO and mlockall from LimitRTPRIO/LimitMEMLOCK alone, and the health
# table says DEGRADED when the limits are not there.
# Usage: bus_access_test.sh PICOPILOT_EXE SOURCE_DIR   (exit 77: not root or a tool missing: skipped)
set -u
exe=$1
src=$2
fail() { echo "FAIL: $*"; cleanup; exit 1; }
[ "$(id -u)" = 0 ] || { echo "not root: skipped"; exit 77; }
for tool in useradd userdel setpriv prlimit /usr/bin/iox-roudi; do
  command -v "$tool" > /dev/null || { echo "$tool missing: skipped"; exit 77; }
done
command -v flock > /dev/null || { echo "flock missing: skipped"; exit 77; }
if [ -e /tmp/iox-unique-roudi.lock ]; then
  flock -n /tmp/iox-unique-roudi.lock true || { echo "a RouDi runs here: skipped"; exit 77; }
  # Left by an earlier RouDi (as root): the next one would purge it too; the service user cannot.
  rm -f /tmp/iox-unique-roudi.lock /tmp/roudi /tmp/roudi.lock /dev/shm/iceoryx_mgmt
fi

tag=$$
svc=ppsvc$tag member=ppmem$tag outsider=ppout$tag
roudi_pid=
cleanup() {
  [ -n "$roudi_pid" ] && kill "$roudi_pid" 2> /dev/null && wait "$roudi_pid" 2> /dev/null
  for u in "$member" "$outsider" "$svc"; do userdel "$u" 2> /dev/null; done
  groupdel "$svc" 2> /dev/null
  rm -f /tmp/iox-unique-roudi.lock /tmp/roudi /tmp/roudi.lock /dev/shm/iceoryx_mgmt "/dev/shm/$svc" /tmp/picopilot \
    /tmp/picopilot.lock "/tmp/ppbus$tag.log" 2> /dev/null
}
trap cleanup EXIT INT TERM
useradd --system --user-group --no-create-home --shell /usr/sbin/nologin "$svc" || fail "useradd $svc"
# A member has the service group as its primary group: RouDi answers through the member's own
# socket, which iceoryx makes mode 660 for the member's primary group.
useradd --system --no-create-home --shell /usr/sbin/nologin -g "$svc" "$member" || fail "useradd $member"
useradd --system --user-group --no-create-home --shell /usr/sbin/nologin "$outsider" || fail "useradd $outsider"
as() { u=$1; shift; setpriv --reuid "$u" --regid "$(id -g "$u")" --init-groups --inh-caps=-all --bounding-set=-all --no-new-privs "$@"; }
demo() { who=$1; shift; (cd / && as "$who" "$exe" demo --config "$src/config/picopilot.yaml" --duration 1 "$@"); }

# The service user's RouDi, with iceoryx's own permissions (the units add UMask=0027).
(cd / && umask 0027 && exec setpriv --reuid "$svc" --regid "$svc" --init-groups --inh-caps=-all \
  --bounding-set=-all --no-new-privs /usr/bin/iox-roudi -c "$src/config/roudi.toml") > /tmp/ppbus$tag.log 2>&1 &
roudi_pid=$!
for i in $(seq 100); do [ -S /tmp/roudi ] && break; sleep 0.1; done
[ -S /tmp/roudi ] || fail "RouDi did not start: $(cat /tmp/ppbus$tag.log)"
ls -l /tmp/roudi /dev/shm/iceoryx_mgmt
[ "$(stat -c %a /tmp/roudi)" = 660 ] || fail "the RouDi socket is not mode 660"
[ "$(stat -c %a /dev/shm/iceoryx_mgmt)" = 660 ] || fail "the management shared memory is not mode 660"

out=$(demo "$member" --bus external 2>&1); rc=$?
[ $rc -eq 0 ] || fail "a member of $svc could not join the bus (rc $rc): $out"
echo "member of $svc: joined"
out=$(timeout 20 sh -c "cd / && setpriv --reuid $outsider --regid $outsider --init-groups --inh-caps=-all --bounding-set=-all --no-new-privs $exe demo --config $src/config/picopilot.yaml --duration 1 --bus external" 2>&1); rc=$?
echo "outsider: rc $rc: $out" | head -3
[ $rc -ne 0 ] || fail "an outsider joined the bus"
echo "$out" | grep -q "add this user to group $svc" || fail "the outsider's refusal does not name the group"

# The outsider squats the lock file of the next RouDi; the service user is told who owns it.
kill "$roudi_pid"; wait "$roudi_pid" 2> /dev/null; roudi_pid=
rm -f /tmp/iox-unique-roudi.lock /tmp/roudi /tmp/roudi.lock /tmp/picopilot /tmp/picopilot.lock
as "$outsider" touch /tmp/iox-unique-roudi.lock
out=$(demo "$svc" 2>&1); rc=$?
echo "squatted: rc $rc: $out" | head -3
[ $rc -ne 0 ] || fail "the bus started over a squatted lock file"
echo "$out" | grep -q "/tmp/iox-unique-roudi.lock belongs to $outsider" || fail "the squatter is not named"
rm -f /tmp/iox-unique-roudi.lock

# Real-time without privilege: the limits alone give SCHED_FIFO and mlockall (where this machine
# lets root raise the limits: a container without CAP_SYS_RESOURCE does not).
if ! prlimit --rtprio=95:95 --memlock=unlimited:unlimited true 2> /dev/null; then
  echo "cannot raise RLIMIT_RTPRIO here (no CAP_SYS_RESOURCE): SCHED_FIFO by the limits not tried"
else
out=$(prlimit --rtprio=95:95 --memlock=unlimited:unlimited sh -c "cd / && setpriv --reuid $svc --regid $svc --init-groups --inh-caps=-all --bounding-set=-all --no-new-privs $exe demo --config $src/config/picopilot.yaml --duration 1" 2>&1); rc=$?
[ $rc -eq 0 ] || fail "demo with the limits (rc $rc): $out"
echo "$out" | grep -q "scheduling as requested" || fail "no SCHED_FIFO with LimitRTPRIO: $out"
echo "$out" | grep -E "^demo_fast" | grep -q fifo || fail "demo_fast is not SCHED_FIFO: $out"
echo "with LimitRTPRIO=95 and LimitMEMLOCK=infinity, no capability: SCHED_FIFO"
fi
out=$(prlimit --rtprio=0:0 --memlock=65536:65536 sh -c "cd / && setpriv --reuid $svc --regid $svc --init-groups --inh-caps=-all --bounding-set=-all --no-new-privs $exe demo --config $src/config/picopilot.yaml --duration 1" 2>&1); rc=$?
echo "$out" | grep -q "DEGRADED" || fail "without the limits the health table does not say DEGRADED: $out"
echo "without the limits: $(echo "$out" | grep -m1 DEGRADED)"
exit 0
