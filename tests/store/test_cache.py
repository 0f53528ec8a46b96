"""The disk cache: round trip, corrupt entries recomputed, atomic writes."""

import json

from store.cache import Cache, code_version


def test_round_trip_and_keys(tmp_path):
    cache = Cache(tmp_path)
    assert cache.get("job", p=1.5) is None
    cache.put("job", {"x": [1.0, 2.5]}, p=1.5)
    assert cache.get("job", p=1.5) == {"x": [1.0, 2.5]}
    assert cache.get("job", p=1.6) is None
    assert len(code_version()) == 16


def test_corrupt_entry_is_detected_and_removed(tmp_path):
    cache = Cache(tmp_path)
    cache.put("job", {"x": 1}, p=2.0)
    path = cache.path("job", p=2.0)
    path.write_text(path.read_text()[:-7])  # truncated, as by a crash mid-write elsewhere
    assert cache.get("job", p=2.0) is None and not path.exists()
    cache.put("job", {"x": 1}, p=2.0)
    entry = json.loads(path.read_text())
    entry["payload"]["x"] = 2  # a flipped value no longer matches its checksum
    path.write_text(json.dumps(entry))
    assert cache.get("job", p=2.0) is None


def test_writes_leave_no_temporary_files(tmp_path):
    cache = Cache(tmp_path)
    for k in range(5):
        cache.put("job", {"k": k}, k=k)
    assert sorted(p.suffix for p in tmp_path.iterdir()) == [".json"] * 5
