-- Schema version 9: each map copy's SHA-256 (hex), so that a save compares a map with the stored
-- one without reading its image. NULL for a copy an older program stored: the next save that
-- carries that map writes it again, with its digest.

ALTER TABLE map_underlays ADD COLUMN image_sha256 TEXT;
ALTER TABLE level_map_underlays ADD COLUMN image_sha256 TEXT;
