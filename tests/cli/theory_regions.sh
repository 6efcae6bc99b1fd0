#!/usr/bin/env bash
# `poise region --json` on the theory's T14/T15 scenes (examples/theory/) against the exact strips of theory §5
# (label E there: exact generator enumeration; the single-support closed forms x_i + (y_i − y_F) F/W and
# [(L − μH)/2, (L + μH)/2] quoted in §2.3, re-derived by hand for each row below).
set -u
poise=$1; dir=$2
fail=0; pass=0
expect() {  # file kind x_lo x_hi  (x_* = exact rational text, "null" for unbounded, "-" for not printed)
  local out; out=$("$poise" region "$dir/$1.json" --json 2>/dev/null); local rc=$?
  local ok=1
  [[ $rc -eq 0 ]] || ok=0
  grep -q "\"kind\": \"$2\"" <<<"$out" || ok=0
  if [[ $3 != - ]]; then
    if [[ $3 == null ]]; then grep -q "\"x_lo\": null" <<<"$out" || ok=0
    else grep -q "\"x_lo\": \"$3\"" <<<"$out" || ok=0; fi
  fi
  if [[ $4 != - ]]; then
    if [[ $4 == null ]]; then grep -q "\"x_hi\": null" <<<"$out" || ok=0
    else grep -q "\"x_hi\": \"$4\"" <<<"$out" || ok=0; fi
  fi
  if ((ok)); then pass=$((pass + 1)); else fail=$((fail + 1)); echo "FAIL: $1 (expected $2 [$3, $4])"; echo "$out" | head -40; fi
}
expect t15a_flat_two_feet        strip 0 1
expect t15b_incline_3_4          strip 0 1
expect t15b_incline_3_4_mu07     empty - -
expect t15b_incline_3_4_force    strip -1/50 113/100
expect t15c_stairs               strip 0 1
expect t15c_stairs_force         strip -1/50 59/50
# T15d: x_hi = 1 + (y_C2 − 0.1)·0.2 with y_C2 the 47-digit decimal of tan 30° written in the file
expect t15d_incline_30           strip -1/50 547735026918962576450914878050195745564760175127/500000000000000000000000000000000000000000000000
expect t15e_curve_force          strip -1/100 21/20
expect t15f_steep_stairs_mu2     strip -1/2 3/2
expect t15f_steep_stairs_mu3     strip -1 2
expect t15g_v_groove             strip -5/13 5/13
expect t15h_floor_ceiling        half-plane null 0
expect t15i_antipodal            plane - -
expect t15j_single_force         line -1/50 -1/50
expect t15j_single_force_04      empty - -
expect t15k_single_tilted        line 2 2
expect t15l_frictionless_v       line 3/2 3/2
expect t14_same_side             empty - -
expect t14_authors_curve_frictionless empty - -
echo "theory regions: $pass passed, $fail failed"
((fail == 0))
