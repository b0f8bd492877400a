-- Schema version 7: a co-design run's winner is a motion *and* a design. A
-- cross_seed row records the design values of the run's winner before and
-- after the pass (JSON {coordinate: value}, as results.design_json), so
-- that the next pass replays a co-design donor at the design its winner was
-- judged with, not at its nominal design. NULL for a run without design keys.
ALTER TABLE cross_seed ADD COLUMN before_design_json TEXT;
ALTER TABLE cross_seed ADD COLUMN after_design_json TEXT;
