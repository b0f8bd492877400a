-- Schema version 5: which process holds a lease, beyond its pid. The kernel
-- reuses pids, so a pid alone cannot tell a dead lease holder from a live
-- process that got its number since (after a kill -9 and a reboot, say).
-- With the holder's start time a claimer on the same host tells them apart
-- and reclaims the runs of a dead holder at once, instead of waiting for
-- the lease (600 s) to expire; `jumpsweep status` warns about them.
-- Format: "<starttime>@<boot id>": /proc/<pid>/stat field 22 (clock ticks
-- after boot) and /proc/sys/kernel/random/boot_id. NULL: unknown (a claim
-- by an older jumpsweep, or no /proc), judged by the pid alone.
ALTER TABLE runs ADD COLUMN pid_start TEXT;               -- of runs.pid, when it claimed
ALTER TABLE cross_seed_claims ADD COLUMN pid_start TEXT;  -- of cross_seed_claims.pid
