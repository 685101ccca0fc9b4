"""The point files of a sweep are written by a thread of the sweep, in groups
(rotorlab.runner.folder.PointWriter, rotorlab._folder.write_atomic_many): every file whole
under its name, nothing left behind after a failure, the failure raised in the sweep."""

from __future__ import annotations

import json

import pytest

from rotorlab._folder import point_path, write_atomic_many
from rotorlab.errors import FolderError
from rotorlab.runner.folder import PointWriter


def _temporaries(d):
    return sorted(p.name for p in d.rglob(".*.tmp"))


def test_a_group_is_written_whole_and_a_failed_rename_leaves_no_temporary(tmp_path):
    """Three files; the second one's name is taken by a folder, so its rename fails: the
    first is in place with its content, the error names the second, the third is not
    written and no temporary file is left."""
    names = [tmp_path / f"{i}.json" for i in range(3)]
    names[1].mkdir()
    with pytest.raises(FolderError) as info:
        write_atomic_many([(p, json.dumps({"i": i})) for i, p in enumerate(names)])
    assert info.value.diagnostics["path"] == str(names[1])
    assert json.loads(names[0].read_text()) == {"i": 0}
    assert not names[2].exists()
    assert _temporaries(tmp_path) == []
    write_atomic_many([(names[2], "two")])
    assert names[2].read_text() == "two"


def test_the_writer_writes_every_point_put_before_close(tmp_path):
    (tmp_path / "points").mkdir()
    records = {i: {"index": i, "values": {"mu": 0.01 * i}, "rows": []} for i in range(40)}
    writer = PointWriter(tmp_path, records)
    for rec in records.values():
        writer.put(rec)
    writer.close()
    for i, rec in records.items():
        assert json.loads(point_path(tmp_path, i).read_text()) == rec
    assert _temporaries(tmp_path) == []


def test_after_a_failed_write_the_writer_raises_and_keeps_only_the_written(tmp_path):
    """The name of point 7's file is taken by a folder: close() raises the FolderError
    naming it, the records keep exactly the points whose files are on disk (each whole),
    and nothing is written after the failure."""
    (tmp_path / "points").mkdir()
    point_path(tmp_path, 7).mkdir()
    records: dict[int, dict] = {}
    writer = PointWriter(tmp_path, records)
    with pytest.raises(FolderError) as info:
        for i in range(20):
            rec = {"index": i, "values": {"mu": 0.01 * i}, "rows": []}
            writer.put(rec)
            records[i] = rec
        writer.close()
    writer.close(check=False)  # as the sweep's clean-up does after an error: idempotent
    assert info.value.diagnostics["path"] == str(point_path(tmp_path, 7))
    on_disk = {int(p.stem) for p in (tmp_path / "points").glob("*.json") if p.is_file()}
    assert 7 not in on_disk and set(records) == on_disk
    for i in on_disk:
        assert json.loads(point_path(tmp_path, i).read_text()) == records[i]
    assert _temporaries(tmp_path) == []
