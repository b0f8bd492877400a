-- Schema version 2: the global search, physical-jump rules and cross-seeding.

-- Every row of a run's search says where it came from.
ALTER TABLE starts ADD COLUMN origin TEXT NOT NULL DEFAULT 'local';  -- global | local | polish | cross-seed
ALTER TABLE starts ADD COLUMN evaluations INTEGER;   -- double simulations (global) or LM iterations + 1
ALTER TABLE starts ADD COLUMN donor_key TEXT;        -- cross-seed: the run whose winner was replayed
ALTER TABLE starts ADD COLUMN pass INTEGER NOT NULL DEFAULT 0;  -- cross-seed pass; 0: the run's own search
ALTER TABLE starts ADD COLUMN violation REAL;        -- graded §7 violation of the final point (0: feasible)

-- The motion's flights and ground clearance (MODEL.md §7: one jump, body above the ground).
ALTER TABLE results ADD COLUMN jumps INTEGER;          -- flights >= 20 ms entered with upward COM velocity
ALTER TABLE results ADD COLUMN unweightings INTEGER;   -- lift-offs entered with downward COM velocity
ALTER TABLE results ADD COLUMN min_clearance_m REAL;   -- lowest non-contact body point over the motion, m
ALTER TABLE results ADD COLUMN min_clearance_point TEXT;  -- ankle | knee | hip | trunk top
ALTER TABLE results ADD COLUMN flights_json TEXT;      -- [{takeoff_time_s, duration_s, takeoff_vz_mps, kind}]
ALTER TABLE results ADD COLUMN best_origin TEXT;       -- the winning row's origin: global | local | polish | cross-seed

-- Cross-seeding: after a sweep's runs finish, each pass replays every run's
-- frozen winner (as of the previous pass) on the other runs of its group
-- (same task, masses, timing, limits and spline layout), polishes the best
-- feasible replays, and keeps an improvement only if it is better by the
-- run's value. One row per (sweep, run, pass) processed: resuming redoes
-- only what has no row.
CREATE TABLE cross_seed (
  sweep_name              TEXT NOT NULL,
  run_key                 TEXT NOT NULL REFERENCES runs (key) ON DELETE CASCADE,
  pass                    INTEGER NOT NULL,   -- 1, 2, ...
  before_performance_m    REAL,               -- the run's value before the pass (NULL: none feasible)
  before_free_points_json TEXT,               -- its winner before the pass
  after_performance_m     REAL,               -- after the pass
  after_free_points_json  TEXT,
  improved                INTEGER NOT NULL,   -- 1: the value improved in this pass
  donor_key               TEXT,               -- improved: the run whose winner gave it
  replays                 INTEGER,            -- donors replayed
  feasible_replays        INTEGER,            -- replays feasible here
  polished                INTEGER,            -- replays polished by LM
  wall_time_s             REAL,
  finished_at             REAL,               -- unix s
  PRIMARY KEY (sweep_name, run_key, pass)
);

-- A finished pass of a sweep: how many runs improved and by how much at most.
CREATE TABLE cross_seed_passes (
  sweep_name    TEXT NOT NULL,
  pass          INTEGER NOT NULL,
  improved_runs INTEGER NOT NULL,
  max_gain_m    REAL NOT NULL,      -- largest improvement of a run's value, m
  finished_at   REAL NOT NULL,
  PRIMARY KEY (sweep_name, pass)
);

-- One process cross-seeds a sweep at a time: its claim, with a lease as
-- for runs (a dead process's claim expires).
CREATE TABLE cross_seed_claims (
  sweep_name       TEXT PRIMARY KEY,
  host             TEXT NOT NULL,
  pid              INTEGER NOT NULL,
  lease_expires_at REAL NOT NULL      -- unix s
);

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
  s.best_origin
FROM v_runs AS v JOIN results AS s ON s.run_key = v.key;
