#!/usr/bin/env bash
# jumpsweep simulate: output, CSV columns, and bad input -> exit 2 naming the key.
set -u
JS="$1"
fail=0
tmp=$(mktemp -d); trap 'rm -rf "$tmp"' EXIT
check() { if eval "$2"; then echo "ok: $1"; else echo "FAIL: $1"; fail=1; fi; }

out=$("$JS" simulate --set init=hold-extend --csv "$tmp/ts.csv"); rc=$?
check "simulate exits 0" "[ $rc -eq 0 ]"
check "summary shows take-off" "grep -q 'take-off' <<<\"\$out\""
check "CSV header is the time-series format of docs/database.md" "head -1 '$tmp/ts.csv' | grep -q '^t_s,x_m,z_m,alpha_foot_rad,q_hip_rad,q_knee_rad,q_ankle_rad,vx_mps,vz_mps,alphad_foot_radps,qd_hip_radps,qd_knee_radps,qd_ankle_radps,tau_hip_Nm,tau_knee_Nm,tau_ankle_Nm,f_heel_n_N,f_heel_t_N,f_toe_n_N,f_toe_t_N,gap_heel_m,gap_toe_m,spring_length_m,spring_tension_N,spring_engaged,com_x_m,com_z_m,com_vx_mps,com_vz_mps,angmom_com_kgm2ps,power_hip_W,power_knee_W,power_ankle_W,vn_heel_mps,vn_toe_mps\$'"
check "CSV has N+1 rows" "[ \$(tail -n +2 '$tmp/ts.csv' | wc -l) -eq 101 ]"
json=$("$JS" simulate --json)
check "--json is one object with jump_height_m" "/usr/bin/python3 -c 'import json,sys; d=json.load(sys.stdin); assert \"jump_height_m\" in d and \"feasible\" in d' <<<\"\$json\""

bad() {  # bad KEY=VALUE, expected text
  msg=$("$JS" simulate --set "$1" 2>&1 >/dev/null); rc=$?
  check "bad input '$1' exits 2" "[ $rc -eq 2 ]"
  check "bad input '$1' names '$2'" "grep -q -- '$2' <<<\"\$msg\""
}
bad "spring.stifness=1" "spring.stiffness"
bad "spring.stiffness=-5" "spring.stiffness"
bad "masses={\"trunk\":-1,\"thigh\":1,\"calf\":1,\"foot\":1}" "masses.trunk"
bad "t_final=0.503" "t_final"
bad "friction=-0.2" "friction"
bad "friction=nan" "friction"
bad "q_start=[0,0.5,0]" "q_start"
bad "spring.activation_angle_deg=30" "spring.activation_angle_deg"
bad "robot=3" "robot"
# The leg (leg.*): lengths > 0, the toe ahead of the ankle, a start posture over the foot.
bad "leg.thigh=-0.2" "leg.thigh"
bad "leg.calf=0" "leg.calf"
bad "leg.toe=0" "leg.toe"
bad "leg.heel=-0.01" "leg.heel"
bad "leg.inertia=hollow" "leg.inertia"
bad "leg.toe=0.02" "q_start: the start posture is not statically stable"
out=$("$JS" simulate --set leg.toe=0.02 --set leg.start=stable-squat 2>&1); rc=$?
check "a short foot stands with leg.start=stable-squat" "[ $rc -eq 0 ]"
bad "init=jump" "init"
bad "limits.motor=dc" "limits.motor"
bad "limits.torque=[20,20]" "limits.torque"
bad "limits.torque=[20,-1,20]" "limits.torque.knee"
bad "limits.no_load_speed=0" "limits.no_load_speed"
bad "motor.rotor_inertia=-0.001" "motor.rotor_inertia"
bad "limits.power=\"fast\"" "limits.power"
# The motor keys: a weaker line needs a larger motor scale; the box's run key is unchanged.
box=$("$JS" simulate --json | /usr/bin/python3 -c 'import json,sys; print(json.load(sys.stdin)["torque_ratio"])')
line=$("$JS" simulate --json --set limits.motor=linear --set limits.no_load_speed=25 | /usr/bin/python3 -c 'import json,sys; print(json.load(sys.stdin)["torque_ratio"])')
check "the line needs a larger motor scale than the box ($line > $box)" "/usr/bin/python3 -c 'import sys; sys.exit(not float(sys.argv[2]) > float(sys.argv[1]) > 0)' $box $line"
out=$("$JS" simulate --set limits.motor=linear --set 'limits.torque=[20,25,15]')
check "simulate prints the motor scale of a speed-dependent motor" "grep -q 'motor scale needed' <<<\"\$out\""
# optimize --db stores the run; a second call finds it finished.
"$JS" optimize --set starts=1 --set search.evaluations=0 --set solver.max_iterations=2 --db "$tmp/o.db" --json > "$tmp/o.json"; rc=$?
check "optimize --db exits 0" "[ $rc -eq 0 ]"
check "optimize --db stored one finished run with samples" "[ \$(sqlite3 '$tmp/o.db' \"select count(*) from runs where status in ('ok','infeasible')\") -eq 1 ] && [ \$(sqlite3 '$tmp/o.db' 'select count(*) from samples') -eq 101 ]"
check "optimize --json has RunResultToJson's keys (engine/result/run_result.h)" "/usr/bin/python3 -c 'import json,sys; d=json.load(open(sys.argv[1])); [d[k] for k in (\"status\",\"jump_height_m\",\"takeoff_time_s\",\"peak_torque_Nm\",\"peak_velocity_radps\",\"spring\",\"starts\",\"free_points\",\"wall_time_s\")]' '$tmp/o.json'"
msg=$("$JS" optimize --set starts=0 --set search.evaluations=0 2>&1); rc=$?
check "optimize starts=0 exits 2 naming starts" "[ $rc -eq 2 ] && grep -q starts <<<\"\$msg\""

msg=$("$JS" optimize --jobs 2147483647 2>&1); rc=$?
check "optimize --jobs 2147483647 exits 2 naming --jobs" "[ $rc -eq 2 ] && grep -q -- --jobs <<<\"\$msg\""
msg=$("$JS" run "$tmp/none.json" --jobs 100000 2>&1); rc=$?
check "run --jobs 100000 exits 2" "[ $rc -eq 2 ] && grep -q -- --jobs <<<\"\$msg\""

"$JS" simulate --bogus >/dev/null 2>&1; rc=$?
check "unknown option exits 2" "[ $rc -eq 2 ]"
exit $fail
