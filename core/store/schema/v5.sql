-- Schema version 5: who saw a resident (SPEC §15). A detection stored by an older program was
-- the robot's: the only source there was.

ALTER TABLE detections ADD COLUMN source TEXT NOT NULL DEFAULT 'robot';
