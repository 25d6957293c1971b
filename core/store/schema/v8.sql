-- Schema version 8: the robot's searches (SPEC §15). Each region the robot searched and when, so
-- that the night learns from the searches that did not find a resident as well as from the
-- sightings. A search names no resident; it is kept and purged as the detections are.

CREATE TABLE searches (
    id          {{ID}},
    home_id     BIGINT NOT NULL REFERENCES homes (id) ON DELETE CASCADE,
    region      TEXT NOT NULL,
    day         TEXT NOT NULL,
    start_time  DOUBLE PRECISION NOT NULL,
    end_time    DOUBLE PRECISION NOT NULL,
    recorded_at BIGINT NOT NULL
);
CREATE INDEX searches_by_day ON searches (home_id, day);
CREATE INDEX searches_by_age ON searches (day);

ALTER TABLE learned_days ADD COLUMN searches INTEGER NOT NULL DEFAULT 0;

-- learned_min_days (SPEC §15), a parameter of the home since this version: SPEC's default before.
ALTER TABLE homes ADD COLUMN learned_min_days INTEGER NOT NULL DEFAULT 3;
