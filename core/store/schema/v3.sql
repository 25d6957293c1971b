-- Schema version 3: musb-belief's two parameters beside the paper's (SPEC §13). A home saved by
-- an older program gets the specification's defaults, which its planner used.

ALTER TABLE homes ADD COLUMN search_detect_prob DOUBLE PRECISION NOT NULL DEFAULT 0.9;
ALTER TABLE homes ADD COLUMN dwell_minutes DOUBLE PRECISION NOT NULL DEFAULT 10;
