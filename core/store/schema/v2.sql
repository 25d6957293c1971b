-- Schema version 2: shared use and personal data (SPEC §8).
-- - A row version per home, with who saved it and when, so that a save based on an older version
--   is refused instead of overwriting another workstation's change.
-- - The history of the plans sent to the robot, with the residents each one searched for.
-- - How many days detections and plans are kept (a setting of the database), and the indexes
--   that find the expired ones without reading them all.

ALTER TABLE homes ADD COLUMN row_version BIGINT NOT NULL DEFAULT 1;
ALTER TABLE homes ADD COLUMN updated_by TEXT NOT NULL DEFAULT '';
ALTER TABLE homes ADD COLUMN updated_at BIGINT NOT NULL DEFAULT 0;
UPDATE homes SET updated_at = created_at;

CREATE TABLE plan_history (
    id      {{ID}},
    home_id BIGINT NOT NULL REFERENCES homes (id) ON DELETE CASCADE,
    day     TEXT NOT NULL,
    sent_at BIGINT NOT NULL,
    sent_by TEXT NOT NULL,
    robot   TEXT NOT NULL,
    plan    TEXT NOT NULL
);
CREATE INDEX plan_history_by_home ON plan_history (home_id, sent_at);
CREATE INDEX plan_history_by_age ON plan_history (sent_at);

CREATE TABLE plan_residents (
    plan_id  BIGINT NOT NULL REFERENCES plan_history (id) ON DELETE CASCADE,
    resident TEXT NOT NULL,
    PRIMARY KEY (plan_id, resident)
);
CREATE INDEX plan_residents_by_resident ON plan_residents (resident);

CREATE INDEX detections_by_age ON detections (day);

INSERT INTO musb_meta (key, value) VALUES ('retention_days', '30');
