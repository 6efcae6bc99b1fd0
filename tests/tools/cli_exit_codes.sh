#!/usr/bin/env bash
# Exit codes of `poise certify`, `poise check`, `poise region` (scene-format.md, tools/poise/command.hpp):
# 0 answered / certified, 1 not certified, 2 bad input naming the file and the JSON path.
# Usage: cli_exit_codes.sh POISE DATA_DIR TMP_DIR
# Expected answers come from theory statics.md: disc r = 1 on a floor with friction is stable on x = 0 below
# J_g = (0, 1) (§4.2, d cos β = 1); point feet on stairs with μ = 2 are stable for 0 < x_G < 1 (§4.6, T16).
set -u
poise=$1 data=$2 tmp=$3
mkdir -p "$tmp"
fail=0

expect() {  # expect CODE DESCRIPTION -- command...
  local want=$1 what=$2; shift 3
  "$@" >"$tmp/out" 2>"$tmp/err"
  local got=$?
  if [[ $got -ne $want ]]; then
    echo "FAIL: $what: exit $got, expected $want: $*"; sed 's/^/  out: /' "$tmp/out"; sed 's/^/  err: /' "$tmp/err"
    fail=1
  else
    echo "ok: $what (exit $got)"
  fi
}
expect_text() {  # expect_text FILE REGEX DESCRIPTION
  if ! grep -Eq -- "$2" "$1"; then
    echo "FAIL: $3: no match for /$2/ in:"; sed 's/^/  /' "$1"; fail=1
  fi
}

disc=$data/disc_on_floor.json stairs=$data/stairs_mu2.json

# certify: 0 certified, 1 not certified (with the counterexample printed), 2 bad input
expect 0 "certify segment below J_g" -- "$poise" certify "$disc" --cg-box 0,0.2,0,0.9
expect_text "$tmp/out" '^certified' "certify prints certified"
expect 1 "certify segment reaching J_g" -- "$poise" certify "$disc" --cg-box 0,0.2,0,1
expect_text "$tmp/out" 'counterexample cg: \(0, 1\)' "the counterexample is J_g = (0, 1)"
expect_text "$tmp/out" 'stability there: critical' "J_g is critical"
expect 1 "certify a box of positive area around a 1-D region" -- "$poise" certify "$disc" --cg-box=-0.1,0.2,0.1,0.5
expect_text "$tmp/out" 'stability there: none' "off the equilibrium line: none"
expect 0 "certify stairs box inside (0, 1)" -- "$poise" certify "$stairs" --cg-box 0.1,0,0.9,3
expect 1 "certify stairs box reaching x = -0.2" -- "$poise" certify "$stairs" --cg-box=-0.2,0,0.5,3 --json
expect_text "$tmp/out" '"certified": false' "JSON says not certified"
expect_text "$tmp/out" '"stability": "(unstable|critical)"' "JSON counterexample verdict"
expect 1 "certify over two scenes, the second failing" -- "$poise" certify "$stairs" "$disc" --cg-box 0.1,0.2,0.9,0.5
expect_text "$tmp/out" "failing scene: $disc" "names the failing scene file"
expect 2 "certify with a malformed box" -- "$poise" certify "$disc" --cg-box 0,0,1
expect 2 "certify with an empty box" -- "$poise" certify "$disc" --cg-box 1,0,0,1
expect 2 "certify without --cg-box" -- "$poise" certify "$disc"
expect 0 "certify --help" -- "$poise" certify --help
expect_text "$tmp/out" 'cg-box' "help documents --cg-box"

# check and region answer with exit 0 whatever the verdict
expect 0 "check stable" -- "$poise" check "$disc" --json
expect_text "$tmp/out" '"stability": "stable"' "check: disc CG at h = 1/2 < 1 is stable"
expect 0 "check unstable" -- "$poise" check "$disc" --cg 0,1.5
expect 0 "check no equilibrium" -- "$poise" check "$stairs" --cg 2,0
expect 0 "region" -- "$poise" region "$stairs"
expect 0 "region --json" -- "$poise" region "$disc" --json

# an arc given by its radius on a normal of irrational length (formerly exit 2): decided exactly in Q(√5).
# By hand (second_order_algebraic.cpp): rolling raises G = (0, 1/2) below the disc centre's height 2/√5,
# s_lim − s = 2√5/5 − 1/2, J_g = (0, 2√5/5)
slope=$data/disc_on_slope_sqrt5.json
expect 0 "check an arc by radius on |n| = sqrt(5)" -- "$poise" check "$slope" --json
expect_text "$tmp/out" '"stability": "stable"' "the disc on the (1, 2) slope is stable at h = 1/2"
expect_text "$tmp/out" '"s_lim_minus_s": "-1/2 \+ 2/5\*sqrt\(5\)"' "s_lim - s printed exactly in Q(sqrt(5))"
expect 0 "check the same disc above the centre" -- "$poise" check "$slope" --cg 0,1
expect_text "$tmp/out" 'stability: unstable' "h = 1 > 2/sqrt(5) is unstable"
expect 0 "contacts writes the radius and the exact centre" -- "$poise" contacts "$slope"
expect_text "$tmp/out" '"sigma": "1/5\*sqrt\(5\)"' "sigma = 1/sqrt(5) printed exactly"
expect 0 "region on Q(sqrt(5)) curvature" -- "$poise" region "$slope" --exact
expect_text "$tmp/out" 'half-line: x_G = 0, from infinitely far below up to \(0, 0\.894427191\) = \(0, 2/5\*sqrt\(5\)\) \(excluded\)' \
  "the region is the half-line below J_g = (0, 2 sqrt(5)/5), its end exact"
expect 0 "region --json on Q(sqrt(5)) curvature" -- "$poise" region "$slope" --json
expect_text "$tmp/out" '"2/5\*sqrt\(5\)"' "the JSON end is exact"
expect_text "$tmp/out" '"complete": true' "the region is complete"
# certify on the same scene: 0 below 2 sqrt(5)/5 = 0.89442..., 1 across it with a rational counterexample
expect 0 "certify below an algebraic end" -- "$poise" certify "$slope" --cg-box 0,0,0,0.894
expect 1 "certify across an algebraic end" -- "$poise" certify "$slope" --cg-box 0,0,0,0.895
expect_text "$tmp/out" 'stability there: (unstable|critical)' "the counterexample past the end is not stable"
expect 1 "certify across an algebraic end, JSON" -- "$poise" certify "$slope" --cg-box 0,0,0,1 --json
expect_text "$tmp/out" '"certified": false' "JSON says not certified"
# By hand (second_order_algebraic.cpp, the V-groove trammel): on the vertical x = 3/5 through the pole, stable
# iff G_y < X_y = (sqrt(5)/2 + sqrt(10)/3 - 1)/5 = 0.2344 (radius arcs of two square classes, formerly refused)
groove=$data/v_groove_two_square_classes.json
expect 0 "check arcs by radius in two square classes" -- "$poise" check "$groove" --json
expect_text "$tmp/out" '"stability": "stable"' "the V-groove body is stable at G_y = 0.2 < X_y"
expect 0 "check the V-groove body above X" -- "$poise" check "$groove" --cg 0.6,0.3
expect_text "$tmp/out" 'stability: unstable' "G_y = 0.3 > X_y is unstable"
expect 0 "region of the V-groove in two square classes" -- "$poise" region "$groove" --exact
expect_text "$tmp/out" 'half-line: x_G = 0\.6 \(= 3/5\), from infinitely far below up to \(0\.6, 0\.234425308428\) = \(3/5, -1/5 \+ 1/10\*sqrt\(5\) \+ 1/15\*sqrt\(10\)\) \(excluded\)' \
  "the region ends at X = (3/5, X_y) exactly"
expect 0 "certify the V-groove below X_y" -- "$poise" certify "$groove" --cg-box 0.6,0,0.6,0.234
expect 1 "certify the V-groove across X_y" -- "$poise" certify "$groove" --cg-box 0.6,0,0.6,0.235

# algebraic contact points (issue 11): the flat soles on the slope 1/2 have their ends P ∓ 0.12 (2, 1)/sqrt(5);
# by hand the left heel is (-1/4 - 6/125 sqrt(5), -1/8 - 3/125 sqrt(5)). `poise contacts` writes them exactly
# (with decimals), its output read again gives the same text, and a malformed algebraic point exits 2
incline=$data/../../../examples/curves/flat_soles_incline_half.json
expect 0 "contacts writes algebraic heel and toe" -- "$poise" contacts "$incline" -o "$tmp/incline_contacts.json"
expect_text "$tmp/incline_contacts.json" '"-1/4 - 6/125\*sqrt\(5\)"' "the heel's x exactly in Q(sqrt(5))"
expect_text "$tmp/incline_contacts.json" '"-1/8 - 3/125\*sqrt\(5\)"' "the heel's y exactly in Q(sqrt(5))"
expect_text "$tmp/incline_contacts.json" '"point_decimal"' "the points' decimals beside them"
expect 0 "contacts of the written scene" -- "$poise" contacts "$tmp/incline_contacts.json" -o "$tmp/incline_again.json"
expect 0 "the written algebraic points read back to the same text" -- cmp "$tmp/incline_contacts.json" "$tmp/incline_again.json"
# the same soles pushed by (12, -5) N at the fixed body point (0.1, 1.5): deciding the inner (irrational) lines
# translates the push's point by an irrational offset. The long-double oracle calls the box's chords on them
# stable (tests/tools/oracle_lines.cpp, "pushed flat soles"): certified (formerly exit 1, the lines left out)
pushed=$data/flat_soles_incline_pushed.json
expect 0 "certify the pushed soles across their irrational inner lines" -- "$poise" certify "$pushed" --cg-box=-0.2,0.9,0.2,1.1
expect_text "$tmp/out" '^certified' "certify prints certified"
expect 1 "certify the pushed soles on a box reaching past the strip" -- "$poise" certify "$pushed" --cg-box=-0.2,0.9,0.4,1.1
printf '%s\n' '{"format": "poise-scene/1", "contacts": [{"point": ["1/2 + sqrt(", 0], "normal": [0, 1],' \
  '"body": {"shape": "corner"}, "ground": {"shape": "line"}}]}' >"$tmp/bad_algebraic_point.json"
expect 2 "a malformed algebraic point" -- "$poise" contacts "$tmp/bad_algebraic_point.json"
expect_text "$tmp/err" 'contacts\[0\]\.point\[0\]: expected an exact number, or an algebraic number' "names the coordinate"

# algebraic contact normals (issue 11): the groove's unit normals (±√3/3, √6/3) by hand (u·u = 1/3 + 2/3 = 1),
# and the filleted ridge's exact u(t) between legs of irrational length; `poise contacts` writes them exactly,
# its output reads back to the same text; a normal of irrational n·n exits 2 naming the path
groove_n=$data/../../../examples/curves/groove_algebraic_normals.json
ridge=$data/../../../examples/curves/filleted_irrational_legs.json
expect 0 "contacts writes algebraic normals" -- "$poise" contacts "$groove_n" -o "$tmp/groove_contacts.json"
expect_text "$tmp/groove_contacts.json" '"-1/3\*sqrt\(3\)"' "the right normal's x exactly in Q(sqrt(3))"
expect_text "$tmp/groove_contacts.json" '"normal_decimal"' "the normals' decimals beside them"
expect 0 "contacts of the written groove" -- "$poise" contacts "$tmp/groove_contacts.json" -o "$tmp/groove_again.json"
expect 0 "the written algebraic normals read back to the same text" -- cmp "$tmp/groove_contacts.json" "$tmp/groove_again.json"
expect 0 "contacts of the ridge: exact fillet normals" -- "$poise" contacts "$ridge" -o "$tmp/ridge_contacts.json"
expect_text "$tmp/ridge_contacts.json" '"normal_decimal"' "the fillet normals written as exact strings (with decimals)"
expect 0 "contacts of the written ridge" -- "$poise" contacts "$tmp/ridge_contacts.json" -o "$tmp/ridge_again.json"
expect 0 "the ridge reads back to the same text" -- cmp "$tmp/ridge_contacts.json" "$tmp/ridge_again.json"
# `check` on the groove: the strip ends are where the cone edges of the two feet meet, by hand x = ±0.2383556157
# (normals 35.26° = atan(1/√2) from vertical, friction edges ±atan(0.3), contact points (∓√6/6, √3/6)); at
# x_G = 0 the load splits evenly (49.05 N up at each foot, by symmetry) and the inflection circles of rolling on
# a line have radius r/2 = 0.025
expect 0 "check on algebraic normals" -- "$poise" check "$groove_n" --cg 0,0.6
expect_text "$tmp/out" '^equilibrium region: strip' "the groove's equilibrium region is a strip"
expect_text "$tmp/out" '-0\.23835561572 <= x_G <= 0\.23835561572' "the strip ends as by hand"
expect_text "$tmp/out" 'left: active, force \([0-9.]+, 49\.05\) N' "half the weight on the left foot"
expect_text "$tmp/out" 'radius 0\.025$' "inflection circle of rolling on a line: r/2"
printf '%s\n' '{"format": "poise-scene/1", "contacts": [{"point": [0, 0], "normal": ["1 + sqrt(2)", 1],' \
  '"body": {"shape": "corner"}, "ground": {"shape": "line"}}]}' >"$tmp/bad_algebraic_normal.json"
expect 2 "a normal of irrational squared length" -- "$poise" contacts "$tmp/bad_algebraic_normal.json"
expect_text "$tmp/err" 'contacts\[0\]\.normal: expected a normal whose squared length is rational' "names the normal"

# bad input: exit 2, message naming the file and the JSON path
bad() {  # bad FILE JSON_PATH_REGEX
  local f=$data/$1
  for cmd in "certify $f --cg-box 0,0,1,1" "check $f --cg 0,0" "region $f"; do
    # shellcheck disable=SC2086
    expect 2 "$cmd" -- "$poise" $cmd
    expect_text "$tmp/err" "$f" "$cmd: message names the file"
    [[ -n $2 ]] && expect_text "$tmp/err" "$2" "$cmd: message names the JSON path"
  done
}
bad bad_negative_friction.json 'contacts\[1\]\.friction'
bad bad_missing_point.json 'contacts\[0\]\.point'
bad bad_zero_radius.json 'contacts\[0\]\.body\.radius'
bad bad_format.json 'format'
bad bad_not_json.json ''
expect 2 "missing file" -- "$poise" check "$data/does_not_exist.json" --cg 0,0
expect_text "$tmp/err" "does_not_exist.json" "missing file named"

exit $fail
