-- Schema version 8: the step-size contract (MODEL.md §7). A result is the
-- winner judged on the step ladder h, h/2, h/4, h/8: feasible at every
-- step, with its J_perf within limits.step_drift of its value at h, and no
-- heel or toe approaching the ground faster than limits.touchdown_speed.
--   max_touchdown_speed_mps  the fastest touchdown at h, m/s
--   step_drift               max_d |J(h/d) - J(h)| / |J(h)| on the ladder
--   converged                1: the winner is feasible on the whole ladder
--                            (every ok result of this schema); 0: not;
--                            NULL: a result stored before this schema
--   touchdowns_json          [{time_s, point, approach_speed_mps, after_jump}] at h
--   ladder_json              [{step, dt_s, performance_m, feasible,
--                              peak_torque_Nm, max_touchdown_speed_mps,
--                              final_trunk_angle_deg, violations}] per step
-- samples gain the heel and toe normal velocities (m/s, + up) at t_k.
ALTER TABLE results ADD COLUMN max_touchdown_speed_mps REAL;
ALTER TABLE results ADD COLUMN step_drift REAL;
ALTER TABLE results ADD COLUMN converged INTEGER;
ALTER TABLE results ADD COLUMN touchdowns_json TEXT;
ALTER TABLE results ADD COLUMN ladder_json TEXT;
ALTER TABLE samples ADD COLUMN vn_heel_mps REAL;
ALTER TABLE samples ADD COLUMN vn_toe_mps REAL;

DROP VIEW v_results;
CREATE VIEW v_results AS
SELECT
  v.*,
  s.jump_height_m, s.jump_distance_m, s.performance_m, s.takeoff_time_s,
  s.peak_torque_hip_Nm, s.peak_torque_knee_Nm, s.peak_torque_ankle_Nm,
  s.peak_velocity_hip_radps, s.peak_velocity_knee_radps, s.peak_velocity_ankle_radps,
  s.peak_normal_force_N, s.spring_engaged, s.engage_time_s, s.rest_length_m,
  s.peak_spring_tension_N, s.peak_spring_energy_J, s.final_trunk_angle_deg,
  s.max_penetration_m, s.torque_ratio, s.velocity_ratio, s.objective, s.best_start,
  s.free_points_json, s.violations_json,
  s.jumps, s.unweightings, s.min_clearance_m, s.min_clearance_point, s.flights_json,
  s.best_origin, s.design_json, s.nominal_performance_m, s.worst_scenario,
  s.max_touchdown_speed_mps, s.step_drift, s.converged, s.touchdowns_json, s.ladder_json
FROM v_runs AS v JOIN results AS s ON s.run_key = v.key;
