"""Issue 12, case 13: a motor name that fits several curves lists them all, the one
Motor.from_catalog takes first, and each is named exactly by its file or its digest."""

import hpr


def test_an_ambiguous_name_lists_every_curve_and_each_is_named_exactly():
    matches = hpr.Motor.catalog_matches("G80")
    assert [(m["sources"][0], round(m["total_impulse_ns"], 1)) for m in matches] == [
        ("AeroTech_G80_2.eng", 94.0),
        ("AeroTech_G80_3.eng", 116.3),
    ]
    taken = hpr.Motor.from_catalog("G80")
    assert taken.total_impulse_ns == matches[0]["total_impulse_ns"]
    for match in matches:
        by_file = hpr.Motor.from_catalog(match["sources"][0])
        by_digest = hpr.Motor.from_catalog(match["openrocket_digest"])
        assert by_file.total_impulse_ns == by_digest.total_impulse_ns == match["total_impulse_ns"]
    assert len(hpr.Motor.catalog_matches("H54")) == 1
