#!/usr/bin/env bash
# Every bad input exits 2 with a message naming the file first, then the place, what was expected and what
# was found; nothing crashes, hangs or runs unbounded (README "Limits and hardening"). One block per row of
# the hardening table: the input that used to crash, hang, exhaust memory or print nan, and its answer now.
# Usage: bad_input.sh POISE EXAMPLES_DIR TMP_DIR
set -u
poise=$1 examples=$2 tmp=$3
rm -rf "$tmp"
mkdir -p "$tmp"
fail=0

# expect CODE DESCRIPTION -- command... (each run is bounded by 60 s: a hang is a failure, not a stuck ctest)
expect() {
  local want=$1 what=$2
  shift 3
  timeout -s KILL 60 "$@" >"$tmp/out" 2>"$tmp/err"
  local got=$?
  if [[ $got -ne $want ]]; then
    echo "FAIL: $what: exit $got, expected $want: $*"
    sed 's/^/  out: /' "$tmp/out" | head -5
    sed 's/^/  err: /' "$tmp/err" | head -5
    fail=1
  else
    echo "ok: $what (exit $got)"
  fi
}
# expect_err REGEX DESCRIPTION: the last command's stderr matches (extended regex)
expect_err() {
  if ! grep -Eq -- "$1" "$tmp/err"; then
    echo "FAIL: $2: no match for /$1/ in stderr:"
    sed 's/^/  /' "$tmp/err" | head -5
    fail=1
  fi
}
# no internal check text or source path in any message
clean_err() {
  # the user's own paths are under $tmp; anything else absolute or a source location is internal
  if sed "s|$tmp/[^ :]*||g" "$tmp/err" | grep -Eq "check '|\.cpp|\.hpp|/work/|/usr/|massless subtree"; then
    echo "FAIL: $1: internal text in the message:"
    sed 's/^/  /' "$tmp/err" | head -5
    fail=1
  fi
}

urdf_head='<?xml version="1.0"?><robot name="r">'
inertial='<inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial>'
joint() {  # joint NAME PARENT CHILD
  echo "<joint name=\"$1\" type=\"revolute\"><parent link=\"$2\"/><child link=\"$3\"/><axis xyz=\"0 0 1\"/><limit lower=\"-1\" upper=\"1\" effort=\"1\" velocity=\"1\"/></joint>"
}

# --- URDF joints forming a cycle base -> a -> b -> a: was SIGSEGV (unbounded recursion)
cycle=$tmp/cycle.urdf
{
  echo "$urdf_head<link name=\"base\"/><link name=\"a\">$inertial</link><link name=\"b\">$inertial</link>"
  joint j1 base a; joint j2 a b; joint j3 b a
  echo "</robot>"
} >"$cycle"
expect 2 "URDF with a joint cycle" -- "$poise" dynamics "$cycle" --q 0,0 --qdd 0,0
expect_err "^poise: error: $cycle: " "the cycle message names the file first"
expect_err "(tree|cycle|reached twice|more than one parent)" "the cycle message says what is wrong"
clean_err "URDF cycle"

# --- XML nested 50,000 deep: was SIGSEGV inside the XML parser after 8 s
deep=$tmp/deep.urdf
python3 -c "import sys; sys.stdout.write('<robot name=\"r\">' + '<a>' * 50000 + '</a>' * 50000 + '</robot>')" >"$deep"
expect 2 "URDF nested 50000 deep" -- "$poise" dynamics "$deep" --joints
expect_err "^poise: error: $deep: expected XML elements nested at most 64 deep, found deeper nesting" "depth message"

# --- URDF mass -1 and a negative inertia: were exit 0 with torques printed
negm=$tmp/negative_mass.urdf
{
  echo "$urdf_head<link name=\"base\"/><link name=\"a\"><inertial><mass value=\"-1\"/><inertia ixx=\"0.1\" ixy=\"0\" ixz=\"0\" iyy=\"0.1\" iyz=\"0\" izz=\"0.1\"/></inertial></link>"
  joint j1 base a; echo "</robot>"
} >"$negm"
expect 2 "URDF mass -1" -- "$poise" dynamics "$negm" --q 0 --qdd 0
expect_err "^poise: error: $negm: link a inertial mass: expected a mass >= 0 kg, found -1" "mass message"
negi=$tmp/negative_inertia.urdf
{
  echo "$urdf_head<link name=\"base\"/><link name=\"a\"><inertial><mass value=\"1\"/><inertia ixx=\"-0.1\" ixy=\"0\" ixz=\"0\" iyy=\"0.1\" iyz=\"0\" izz=\"0.1\"/></inertial></link>"
  joint j1 base a; echo "</robot>"
} >"$negi"
expect 2 "URDF negative inertia" -- "$poise" dynamics "$negi" --q 0 --qdd 0
expect_err "^poise: error: $negi: link a inertial inertia: expected a physical inertia .*negative principal moment" \
  "inertia message (not a massless subtree)"
clean_err "negative inertia"
tri=$tmp/triangle.urdf
{
  echo "$urdf_head<link name=\"base\"/><link name=\"a\"><inertial><mass value=\"1\"/><inertia ixx=\"0.1\" ixy=\"0\" ixz=\"0\" iyy=\"0.1\" iyz=\"0\" izz=\"0.5\"/></inertial></link>"
  joint j1 base a; echo "</robot>"
} >"$tri"
expect 2 "URDF inertia violating the triangle inequality" -- "$poise" dynamics "$tri" --q 0 --qdd 0
expect_err "triangle inequality" "triangle message"
bad_xml=$tmp/bad.urdf
echo '<robot name="r"><link name="a"></robot>' >"$bad_xml"
expect 2 "URDF that is not XML" -- "$poise" dynamics "$bad_xml" --joints
expect_err "^poise: error: $bad_xml: expected a valid URDF, found " "urdfdom's text comes after the file name"

# --- poise dynamics --q nan / inf, --gravity nan,0,0, DH link length 1e308: were exit 0 printing nan/inf
rr=$examples/models/planar_2r.json
expect 0 "dynamics on a good model" -- "$poise" dynamics "$rr" --q 0.1,0.2 --qdd 0,0
for q in nan inf -inf 1e999; do
  expect 2 "dynamics --q $q" -- "$poise" dynamics "$rr" --q "$q,0" --qdd 0,0
  expect_err "^poise: error: --q: entry 1: expected a finite number of magnitude at most 1e\+09, found $q" "--q $q message"
done
expect 2 "dynamics --gravity nan,0,0" -- "$poise" dynamics "$rr" --q 0,0 --qdd 0,0 --gravity nan,0,0
expect_err "^poise: error: --gravity: entry 1: expected a finite number" "--gravity nan message"
expect 2 "dynamics --gravity 1,2" -- "$poise" dynamics "$rr" --q 0,0 --qdd 0,0 --gravity 1,2
expect_err "^poise: error: --gravity: expected 3 comma-separated numbers \(gx,gy,gz \[m/s\^2\]\), found 2" \
  "--gravity 1,2 asks for gx,gy,gz (not one per joint)"
big=$tmp/big_dh.json
echo '{"links": [{"parent": 0, "a": 1e308, "mass": 1, "inertia": [0.1, 0.1, 0.1]}]}' >"$big"
expect 2 "DH link length 1e308" -- "$poise" dynamics "$big" --q 0 --qdd 0
expect_err "^poise: error: $big: links\[0\]\.a: expected a finite number of magnitude at most 1e\+09, found 1e\+308" \
  "DH magnitude message"
negdh=$tmp/neg_dh.json
echo '{"links": [{"parent": 0, "mass": 1, "inertia": [0.1, -0.1, 0.1]}]}' >"$negdh"
expect 2 "DH negative inertia" -- "$poise" dynamics "$negdh" --q 0 --qdd 0
expect_err "links\[0\]\.inertia: expected a physical inertia" "DH inertia message"

# --- poise walk --kp nan / --hip-rate nan: were silently ignored; --kp inf was accepted
level=$examples/walkers/level.json
for opt in "--kp nan" "--kp inf" "--kd nan" "--hip-rate nan" "--hip-rate inf"; do
  # shellcheck disable=SC2086
  expect 2 "walk $opt" -- "$poise" walk "$level" --steps 1 $opt
  expect_err "^poise: error: ${opt% *}: expected a finite number" "walk $opt message"
done

# --- walker spec max_dt 1e-12 or tolerances 1e-300: ran for minutes
spec() {  # spec FILE OPTIONS_JSON
  echo "{\"format\": \"poise-walker/1\", \"model\": \"kneed\", \"gains\": {\"kp\": 6, \"kd\": 0}, \"options\": $2}" >"$1"
}
spec "$tmp/max_dt.json" '{"max_dt": 1e-12}'
expect 2 "walker max_dt 1e-12" -- "$poise" walk "$tmp/max_dt.json"
expect_err "^poise: error: $tmp/max_dt.json: options.max_dt: expected a number >= 1e-06 s \(limit\), found 1e-12" "max_dt message"
for key in abs_tol rel_tol event_tol; do
  spec "$tmp/$key.json" "{\"$key\": 1e-300}"
  expect 2 "walker $key 1e-300" -- "$poise" walk "$tmp/$key.json"
  expect_err "options.$key: expected a number >= 1e-14" "$key message"
done

# --- walker spec sample_dt 1e-12 with --svg: 4 GB of memory in 30 s
spec "$tmp/sample_dt.json" '{"sample_dt": 1e-12}'
expect 2 "walker sample_dt 1e-12 with --svg" -- "$poise" walk "$tmp/sample_dt.json" --svg "$tmp/svg"
expect_err "^poise: error: $tmp/sample_dt.json: options.sample_dt: expected at most 1e\+06 recorded samples" "sample message"

# --- scenes with 10^5 contacts (was still running at 60 s, 450 MB) and one above the limit
contacts_scene() {  # contacts_scene FILE N
  python3 - "$1" "$2" <<'PY'
import json, sys
n = int(sys.argv[2])
cs = [{"id": "c%d" % i, "point": [i, 0], "normal": [0, 1], "friction": 0.5, "kappa_m": 1, "kappa_f": 0} for i in range(n)]
json.dump({"format": "poise-scene/1", "contacts": cs}, open(sys.argv[1], "w"))
PY
}
contacts_scene "$tmp/c100000.json" 100000
expect 2 "scene with 100000 contacts" -- "$poise" check "$tmp/c100000.json" --cg 0,1
expect_err "^poise: error: $tmp/c100000.json: contacts: expected at most 1024 contacts, found 100000" "contact limit message"
contacts_scene "$tmp/c65.json" 65
expect 2 "dynamic criterion with 65 contacts" -- "$poise" check "$tmp/c65.json" --cg 1,1 --criterion dynamic
expect_err "dynamic criterion: at most 64 contacts, got 65" "dynamic contact limit message"
contacts_scene "$tmp/c4097.json" 4097
expect 2 "scene with 4097 contacts" -- "$poise" region "$tmp/c4097.json"
expect_err "found 4097" "4097 contacts message"

# --- JSON numbers 1e309 ... 1e400: were "invalid JSON: number overflow"; they are the decimals they spell
big_scene=$tmp/big_numbers.json
echo '{"format": "poise-scene/1", "mass": 1e309, "gravity": 1E+400, "contacts": [{"point": [0, 0], "normal": [0, 1e400], "friction": 1e-400, "kappa_m": 1, "kappa_f": 0}]}' >"$big_scene"
expect 0 "scene with numbers 1e309..1e400" -- "$poise" contacts "$big_scene"
if ! grep -q '"0"' "$tmp/out" || ! grep -q '1/1000000000000000000000000000000000000000' "$tmp/out"; then
  echo "FAIL: 1e-400 friction not written as the exact rational 1/10^400"; fail=1
fi
echo '{"format": "poise-scene/1", "mass": 1e401, "contacts": []}' >"$tmp/e401.json"
expect 2 "scene number 1e401 (beyond the exponent limit)" -- "$poise" contacts "$tmp/e401.json"
expect_err "^poise: error: $tmp/e401.json: mass: expected a number of at most 1000 significant digits and a decimal exponent within \+-400, found 1e401" \
  "exponent limit message"

# --- oversized files are refused before they are read
head -c $((16 * 1024 * 1024 + 1)) /dev/zero | tr '\0' ' ' >"$tmp/huge.json"
expect 2 "scene file above 16 MiB" -- "$poise" check "$tmp/huge.json" --cg 0,1
expect_err "expected a file of at most 16777216 bytes, found 16777217 bytes" "size limit message"
expect 2 "push spec file above 16 MiB" -- "$poise" push "$tmp/huge.json"
expect_err "^poise: error: $tmp/huge.json: expected a file of at most 16777216 bytes, found 16777217 bytes" \
  "push spec size limit message"
expect 2 "push spec from an endless device (read stops past the limit)" -- "$poise" push /dev/zero
expect_err "^poise: error: /dev/zero: expected a file of at most 16777216 bytes" "push spec endless device message"

# --- algebraic centres of curvature ("a + b*sqrt(m)", README "Generic curves"): malformed, negative radicand,
# off the normal line, oversized; each an error at its JSON path, never a silently different scene
alg_scene() {  # alg_scene FILE CENTRE_JSON
  echo "{\"format\": \"poise-scene/1\", \"contacts\": [{\"point\": [0, 0], \"normal\": [1, 2], \"friction\": 1,
    \"body\": {\"shape\": \"arc\", \"centre\": $2}, \"ground\": {\"shape\": \"line\"}}]}" >"$1"
}
alg_scene "$tmp/alg_ok.json" '["1/5*sqrt(5)", "2/5*sqrt(5)"]'
expect 0 "algebraic centre on the normal line" -- "$poise" check "$tmp/alg_ok.json" --cg 0,1
alg_scene "$tmp/alg_open.json" '["1/2 + sqrt(", 1]'
expect 2 "algebraic centre: malformed sqrt(" -- "$poise" check "$tmp/alg_open.json" --cg 0,1
expect_err "^poise: error: $tmp/alg_open.json: contacts\[0\]\.body\.centre\[0\]: expected an exact number, or an algebraic number .*found \"1/2 \+ sqrt\(\" \(malformed at character 12" \
  "malformed sqrt( message"
clean_err "malformed sqrt("
alg_scene "$tmp/alg_neg.json" '["sqrt(-5)", 1]'
expect 2 "algebraic centre: negative radicand" -- "$poise" check "$tmp/alg_neg.json" --cg 0,1
expect_err "^poise: error: $tmp/alg_neg.json: contacts\[0\]\.body\.centre\[0\]: .*negative radicand -5" "negative radicand message"
alg_scene "$tmp/alg_off.json" '["1/5*sqrt(5)", "1/5*sqrt(5)"]'
expect 2 "algebraic centre off the normal line" -- "$poise" check "$tmp/alg_off.json" --cg 0,1
expect_err "^poise: error: $tmp/alg_off.json: contacts\[0\]\.body\.centre: expected a centre of curvature on the contact's normal line, other than the contact point, found \[1/5\*sqrt\(5\), 1/5\*sqrt\(5\)\] \(off the normal line" \
  "off the normal line message"
alg_scene "$tmp/alg_big.json" "[\"$(printf '1 + %.0s' $(seq 1 5000))1\", 1]"
expect 2 "algebraic centre: oversized expression" -- "$poise" check "$tmp/alg_big.json" --cg 0,1
expect_err "^poise: error: $tmp/alg_big.json: contacts\[0\]\.body\.centre\[0\]: .*at most 4096 characters, found 20001" "oversized expression message"
alg_scene "$tmp/alg_rad.json" "[\"sqrt($(printf '7%.0s' $(seq 1 300)))\", 1]"
expect 2 "algebraic centre: oversized radicand" -- "$poise" check "$tmp/alg_rad.json" --cg 0,1
expect_err "^poise: error: $tmp/alg_rad.json: contacts\[0\]\.body\.centre\[0\]: .*a radicand of at most 200 digits, found 300" "oversized radicand message"

# the exact type's term limit (limits::max_algebraic_terms): a centre C = S·(1, 2) with S the sum of the square
# roots of the first 12 primes; 1/σ = 1/S lies in a field of degree 2^12 and needs more than 1024 terms
sum12=$(printf 'sqrt(%s) + ' 2 3 5 7 11 13 17 19 23 29 31)sqrt\(37\)
sum12_2=$(printf '2*sqrt(%s) + ' 2 3 5 7 11 13 17 19 23 29 31)2*sqrt\(37\)
alg_scene "$tmp/alg_terms.json" "[\"$sum12\", \"$sum12_2\"]"
expect 2 "algebraic centre beyond the term limit" -- "$poise" check "$tmp/alg_terms.json" --cg 0,1
expect_err "^poise: error: $tmp/alg_terms.json: contacts\[0\]: expected curvatures whose exact values stay within 1024 terms.*more than the limit of 1024" \
  "term limit message"

# --- Ctrl-C: long runs exit cleanly with a message and status 130. timeout(1) delivers the SIGINT twice (to
# the child, then to its process group) microseconds apart: the same request, never a kill. Each run below
# takes far longer than the 2 s before the signal; -k: still running 30 s after it is a hang
interrupted() {  # interrupted DESCRIPTION -- command...
  local what=$1
  shift 2
  timeout --preserve-status -k 30 -s INT 2 "$@" >"$tmp/out" 2>"$tmp/err"
  local got=$?
  if [[ $got -ne 130 ]] || ! grep -q "^poise: interrupted" "$tmp/err"; then
    echo "FAIL: SIGINT during $what: exit $got, stderr: $(tail -c 200 "$tmp/err")"; fail=1
  else
    echo "ok: SIGINT during $what (exit 130, 'poise: interrupted')"
  fi
}
interrupted "a walk" -- "$poise" walk "$level" --steps 100000
# 1024 contacts: one exact verdict takes about a minute (limits.hpp)
contacts_scene "$tmp/c1024.json" 1024
interrupted "poise region (1024 contacts)" -- "$poise" region "$tmp/c1024.json"
interrupted "poise certify (1024 contacts)" -- "$poise" certify "$tmp/c1024.json" --cg-box 1,1,2,2
interrupted "poise sweep (1024 contacts, 2 workers)" -- "$poise" sweep "$tmp/c1024.json" --x 0:1000:50 --y 0:1:50 \
  -o "$tmp/sweep.svg" -j 2
# 3 controllers x 360 directions, a bisection of simulations each; its progress line is ended before the message
interrupted "poise push --capacity (2 workers)" -- "$poise" push "$examples/push/double_level_forward.json" \
  --capacity --directions 360 --threads 2

exit $fail
