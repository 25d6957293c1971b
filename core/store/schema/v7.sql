-- Schema version 7: L_l by weekday (SPEC §15). learned_weekdays holds each weekday's tables in
-- the layout of learned; learned_days.weekday_learned says a day went into its weekday's tables
-- too, so that a weekday counts as seen only for the days learned since (a day learned by an
-- older program went into the all-days tables alone).

ALTER TABLE learned_days ADD COLUMN weekday_learned INTEGER NOT NULL DEFAULT 0;

CREATE TABLE learned_weekdays (
    home_id      BIGINT NOT NULL REFERENCES homes (id) ON DELETE CASCADE,
    resident     TEXT NOT NULL,
    weekday      INTEGER NOT NULL,
    slot_seconds DOUBLE PRECISION NOT NULL,
    regions      TEXT NOT NULL,
    slot_indices {{BLOB}} NOT NULL,
    slot_values  {{BLOB}} NOT NULL,
    PRIMARY KEY (home_id, resident, weekday)
);
