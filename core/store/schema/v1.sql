-- M-USB Studio's database, schema version 1: the homes, their residents and schedules, the
-- detections and the learned behaviour L_l (SPEC §8).
--
-- One script for SQLite and PostgreSQL: {{ID}} is an auto-numbered primary key and {{BLOB}} a byte
-- string in the database at hand. Statements end with ';' at the end of a line. Times of day are
-- seconds since midnight, days "YYYY-MM-DD", instants milliseconds since 1970 (UTC).
--
-- Shipped as released: never edit it. A change is a new script vN+1.sql.

CREATE TABLE musb_meta (
    key   TEXT PRIMARY KEY,
    value TEXT NOT NULL
);

CREATE TABLE homes (
    id                    {{ID}},
    name                  TEXT NOT NULL UNIQUE,
    own_room_weight       DOUBLE PRECISION NOT NULL,
    robot_start_region    TEXT NOT NULL,
    robot_speed           DOUBLE PRECISION NOT NULL,
    sensing_range         DOUBLE PRECISION NOT NULL,
    dt                    DOUBLE PRECISION NOT NULL,
    analyzer_dt           DOUBLE PRECISION NOT NULL,
    learned_slot          DOUBLE PRECISION NOT NULL,
    p_a                   DOUBLE PRECISION NOT NULL,
    a                     DOUBLE PRECISION NOT NULL,
    b                     DOUBLE PRECISION NOT NULL,
    gamma                 DOUBLE PRECISION NOT NULL,
    alpha                 DOUBLE PRECISION NOT NULL,
    cooldown              INTEGER NOT NULL,
    search_seconds_per_m2 DOUBLE PRECISION NOT NULL,
    h_drives              INTEGER NOT NULL,
    map_path              TEXT NOT NULL,
    -- Unknown members of the file, as JSON objects (NULL: none).
    extra_top             TEXT,
    extra_musb            TEXT,
    extra_robot           TEXT,
    extra_parameters      TEXT,
    -- Unknown members whose owner is not in the home: {"feature": {id: {…}}, …}.
    extra_other           TEXT,
    created_at            BIGINT NOT NULL
);

CREATE TABLE room_classes (
    home_id           BIGINT NOT NULL REFERENCES homes (id) ON DELETE CASCADE,
    class_key         TEXT NOT NULL,
    ord               INTEGER NOT NULL,
    name              TEXT NOT NULL,
    spare_time_weight DOUBLE PRECISION NOT NULL,
    is_private        INTEGER NOT NULL,
    color             TEXT NOT NULL,
    extra             TEXT,
    PRIMARY KEY (home_id, class_key)
);

-- polygon: the normalised outer ring as JSON [[x, y], …] (closed, counter-clockwise);
-- robot_quiet: [[start, end], …] in seconds; extra_quiet: {index: {…}} of those windows.
CREATE TABLE regions (
    home_id          BIGINT NOT NULL REFERENCES homes (id) ON DELETE CASCADE,
    region_key       TEXT NOT NULL,
    ord              INTEGER NOT NULL,
    name             TEXT NOT NULL,
    class_key        TEXT NOT NULL,
    polygon          TEXT NOT NULL,
    robot_allowed    INTEGER NOT NULL,
    robot_quiet      TEXT NOT NULL,
    extra            TEXT,
    extra_properties TEXT,
    extra_geometry   TEXT,
    extra_quiet      TEXT,
    PRIMARY KEY (home_id, region_key)
);

CREATE TABLE doorways (
    home_id          BIGINT NOT NULL REFERENCES homes (id) ON DELETE CASCADE,
    doorway_key      TEXT NOT NULL,
    ord              INTEGER NOT NULL,
    region_a         TEXT NOT NULL,
    region_b         TEXT NOT NULL,
    a_x              DOUBLE PRECISION NOT NULL,
    a_y              DOUBLE PRECISION NOT NULL,
    b_x              DOUBLE PRECISION NOT NULL,
    b_y              DOUBLE PRECISION NOT NULL,
    closed           INTEGER NOT NULL,
    extra            TEXT,
    extra_properties TEXT,
    extra_geometry   TEXT,
    PRIMARY KEY (home_id, doorway_key)
);

CREATE TABLE residents (
    home_id      BIGINT NOT NULL REFERENCES homes (id) ON DELETE CASCADE,
    resident_key TEXT NOT NULL,
    ord          INTEGER NOT NULL,
    name         TEXT NOT NULL,
    room         TEXT NOT NULL,
    speed        DOUBLE PRECISION NOT NULL,
    extra        TEXT,
    PRIMARY KEY (home_id, resident_key)
);

-- days: "mon,thu" (empty: daily); on_date: "YYYY-MM-DD" (empty: recurring).
CREATE TABLE schedule_items (
    home_id      BIGINT NOT NULL,
    resident_key TEXT NOT NULL,
    ord          INTEGER NOT NULL,
    start_time   DOUBLE PRECISION NOT NULL,
    end_time     DOUBLE PRECISION NOT NULL,
    region       TEXT NOT NULL,
    available    INTEGER NOT NULL,
    title        TEXT NOT NULL,
    days         TEXT NOT NULL,
    on_date      TEXT NOT NULL,
    extra        TEXT,
    PRIMARY KEY (home_id, resident_key, ord),
    FOREIGN KEY (home_id, resident_key) REFERENCES residents (home_id, resident_key) ON DELETE CASCADE
);

CREATE TABLE absences (
    home_id      BIGINT NOT NULL,
    resident_key TEXT NOT NULL,
    ord          INTEGER NOT NULL,
    from_date    TEXT NOT NULL,
    to_date      TEXT NOT NULL,
    reason       TEXT NOT NULL,
    extra        TEXT,
    PRIMARY KEY (home_id, resident_key, ord),
    FOREIGN KEY (home_id, resident_key) REFERENCES residents (home_id, resident_key) ON DELETE CASCADE
);

-- The nav2 map drawn under the floor: the yaml at homes.map_path and the image it names.
CREATE TABLE map_underlays (
    home_id    BIGINT PRIMARY KEY REFERENCES homes (id) ON DELETE CASCADE,
    yaml       {{BLOB}} NOT NULL,
    image_name TEXT NOT NULL,
    image      {{BLOB}}
);

-- Detections refer to residents and regions by id, not by row: saving a home rewrites its rows.
CREATE TABLE detections (
    id          {{ID}},
    home_id     BIGINT NOT NULL REFERENCES homes (id) ON DELETE CASCADE,
    resident    TEXT NOT NULL,
    region      TEXT NOT NULL,
    day         TEXT NOT NULL,
    time_of_day DOUBLE PRECISION NOT NULL,
    recorded_at BIGINT NOT NULL
);
CREATE INDEX detections_by_day ON detections (home_id, day);
CREATE INDEX detections_by_resident ON detections (home_id, resident);

-- L_l (Eq. 5–6): one row per resident, keyed inside by slot and region id: the slots learned so
-- far (slot_indices, little-endian 16-bit slot numbers of slot_seconds each; a slot not listed is
-- uniform) and, slot after slot, the distribution over the regions named in regions (a JSON
-- array of region ids) as little-endian doubles.
CREATE TABLE learned (
    home_id      BIGINT NOT NULL REFERENCES homes (id) ON DELETE CASCADE,
    resident     TEXT NOT NULL,
    slot_seconds DOUBLE PRECISION NOT NULL,
    regions      TEXT NOT NULL,
    slot_indices {{BLOB}} NOT NULL,
    slot_values  {{BLOB}} NOT NULL,
    PRIMARY KEY (home_id, resident)
);

-- The days whose detections have updated L_l: each day once.
CREATE TABLE learned_days (
    home_id    BIGINT NOT NULL REFERENCES homes (id) ON DELETE CASCADE,
    day        TEXT NOT NULL,
    learned_at BIGINT NOT NULL,
    detections INTEGER NOT NULL,
    PRIMARY KEY (home_id, day)
);
