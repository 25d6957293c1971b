-- Schema version 4: homes on several floors (SPEC §14): levels, lifts and stairs.
-- A home stored by an older program has no rows in levels: it is one level, L0, and loads as
-- before. Its regions and doorways get the level '' (the first level) and its residents take the
-- stairs, as a home file without these members reads.

ALTER TABLE regions ADD COLUMN level_key TEXT NOT NULL DEFAULT '';
ALTER TABLE doorways ADD COLUMN level_key TEXT NOT NULL DEFAULT '';
ALTER TABLE residents ADD COLUMN stairs INTEGER NOT NULL DEFAULT 1;

-- Bottom to top by ord; map_path: that level's nav2 map.yaml, relative to the home file.
CREATE TABLE levels (
    home_id   BIGINT NOT NULL REFERENCES homes (id) ON DELETE CASCADE,
    level_key TEXT NOT NULL,
    ord       INTEGER NOT NULL,
    name      TEXT NOT NULL,
    elevation DOUBLE PRECISION NOT NULL,
    map_path  TEXT NOT NULL,
    extra     TEXT,
    PRIMARY KEY (home_id, level_key)
);

-- kind: 'lift' or 'stairs'; out_of_service: [[start, end], …] in seconds; extra_out_of_service:
-- {index: {…}} of those windows. The lift members are kept for stairs too (their defaults).
CREATE TABLE connectors (
    home_id                BIGINT NOT NULL REFERENCES homes (id) ON DELETE CASCADE,
    connector_key          TEXT NOT NULL,
    ord                    INTEGER NOT NULL,
    name                   TEXT NOT NULL,
    kind                   TEXT NOT NULL,
    ride_seconds_per_level DOUBLE PRECISION NOT NULL,
    door_seconds           DOUBLE PRECISION NOT NULL,
    mean_wait_seconds      DOUBLE PRECISION NOT NULL,
    robot_allowed          INTEGER NOT NULL,
    out_of_service         TEXT NOT NULL,
    seconds                DOUBLE PRECISION NOT NULL,
    extra                  TEXT,
    extra_properties       TEXT,
    extra_geometry         TEXT,
    extra_out_of_service   TEXT,
    PRIMARY KEY (home_id, connector_key)
);

-- One row per stop, in order: its level, its region and its door in that level's frame.
CREATE TABLE connector_stops (
    home_id       BIGINT NOT NULL,
    connector_key TEXT NOT NULL,
    ord           INTEGER NOT NULL,
    level_key     TEXT NOT NULL,
    region        TEXT NOT NULL,
    door_x        DOUBLE PRECISION NOT NULL,
    door_y        DOUBLE PRECISION NOT NULL,
    extra         TEXT,
    PRIMARY KEY (home_id, connector_key, ord),
    FOREIGN KEY (home_id, connector_key) REFERENCES connectors (home_id, connector_key) ON DELETE CASCADE
);
