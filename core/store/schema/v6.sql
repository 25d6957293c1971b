-- Schema version 6: each level's own map underlay (SPEC §14, §12), the yaml at levels.map_path
-- and the image it names, byte for byte as map_underlays keeps musb.map's. Not tied to the levels
-- rows, which every save rewrites: a row for a level that is gone, or that names no map, is
-- dropped by the save that makes it so.

CREATE TABLE level_map_underlays (
    home_id    BIGINT NOT NULL REFERENCES homes (id) ON DELETE CASCADE,
    level_key  TEXT NOT NULL,
    yaml       {{BLOB}} NOT NULL,
    image_name TEXT NOT NULL,
    image      {{BLOB}},
    PRIMARY KEY (home_id, level_key)
);
