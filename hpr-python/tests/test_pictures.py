"""The pictures and exports from Python: the rocket drawn, a flight's plots, a run's
pictures, KML and GeoJSON read back with independent libraries (fastkml, geojson, shapely)
and every coordinate checked against the flight's own latitude and longitude, and pandas."""

import json
import math
import xml.etree.ElementTree as ET

import pytest

import hpr
from conftest import first_rocket

SVG = "{http://www.w3.org/2000/svg}"

# WGS 84 (NIMA TR8350.2): the semi-major axis and flattening, for an independent small-offset
# conversion of east and north metres into degrees (meridian and prime-vertical radii).
A_M = 6378137.0
F = 1 / 298.257223563


def classes(svg):
    root = ET.fromstring(svg)
    return {c for element in root.iter() for c in element.get("class", "").split()}


def local_degrees(lat0_deg, lon0_deg, east_m, north_m, up_m=0.0):
    """Latitude and longitude of a point east_m, north_m and up_m from a pad at sea level, its
    horizontal offsets as arcs of the meridian and prime-vertical circles raised by up_m."""
    e2 = F * (2 - F)
    phi = math.radians(lat0_deg)
    w = math.sqrt(1 - e2 * math.sin(phi) ** 2)
    meridian_m = A_M * (1 - e2) / w**3
    prime_m = A_M / w
    return (
        lat0_deg + math.degrees(north_m / (meridian_m + up_m)),
        lon0_deg + math.degrees(east_m / ((prime_m + up_m) * math.cos(phi))),
    )


@pytest.fixture(scope="module")
def run():
    site = hpr.Environment(32.99, -106.97, 1400.0, wind_speed_m_s=5.0, wind_from_deg=270.0)
    return hpr.MonteCarlo(
        first_rocket(), site, 1.8, runs=40, seed=3, inclination_deg=85.0, heading_deg=270.0,
        wind_sd_fraction=0.2, wind_from_sd_deg=15.0, mass_sd_fraction=0.03,
    )


def test_the_rocket_draws_every_part_with_its_cg_and_cp(rocket, tmp_path):
    svg = rocket.draw(tmp_path / "rocket.svg")
    assert (tmp_path / "rocket.svg").read_text() == svg == rocket._repr_svg_()
    found = classes(svg)
    for kind in ["nose", "tube", "fin-plan", "inner-tube", "motor", "mass", "cg", "cp", "caption"]:
        assert kind in found, kind
    caption = " ".join(t.text or "" for t in ET.fromstring(svg).iter(SVG + "text"))
    assert f"static margin {rocket.static_margin_cal(0.0, 0.3):.2f} cal" in caption
    assert f"length {rocket.length_m:.3f} m" in caption


@pytest.mark.parametrize("kind", ["altitude_speed", "trajectory", "stability", "drag"])
def test_each_flight_plot_is_an_svg_chart(first_flight, kind, tmp_path):
    svg = first_flight.plot(kind, tmp_path / f"{kind}.svg")
    root = ET.fromstring(svg)
    assert root.tag == SVG + "svg"
    lines = list(root.iter(SVG + "polyline"))
    assert len(lines) >= 2, kind
    texts = [(t.text or "").strip() for t in root.iter(SVG + "text")]
    if kind in ("altitude_speed", "stability"):
        assert "apogee" in texts and "rail_exit" in texts


def test_an_unknown_plot_is_refused_with_the_kinds(first_flight):
    with pytest.raises(hpr.HprError, match="a flight plot is one of altitude_speed, trajectory, stability, drag"):
        first_flight.plot("height")


def test_the_kml_read_back_holds_the_flights_own_latitude_and_longitude(first_flight, tmp_path):
    from fastkml import kml

    path = tmp_path / "flight.kml"
    first_flight.to_kml(path, name="first flight")
    document = kml.KML.parse(str(path))
    placemarks = list(document.features[0].features)
    line = [f for f in placemarks if type(f).__name__ == "Placemark"][0].geometry
    track = first_flight.geodetic_track()
    assert len(track["latitude_deg"]) == len(first_flight)
    tol_deg, tol_m = 1e-9, 1e-3
    points = list(zip(track["latitude_deg"], track["longitude_deg"], track["altitude_m"]))
    # fastkml drops a point that repeats the one before (an event's row at a step's end): every
    # point it reads is the next of the track's, in order, and only repeats are missing.
    j = 0
    for lon, lat, alt in line.coords:
        while j < len(points) and not (
            abs(lat - points[j][0]) <= tol_deg and abs(lon - points[j][1]) <= tol_deg and abs(alt - points[j][2]) <= tol_m
        ):
            j += 1
        assert j < len(points), (lon, lat, alt)
        j += 1
    assert len(line.coords) >= len(points) - len(first_flight.events)
    # The track is the recording's rows, moved from the pad: check it on the tangent plane too.
    east, north = first_flight["position_east_m"], first_flight["position_north_m"]
    up = first_flight["position_up_m"] + 1400.0
    for (lat, lon, _), e, n, u in zip(points, east, north, up):
        la, lo = local_degrees(32.99, -106.97, e, n, u)
        assert abs(lat - la) < 1e-6 and abs(lon - lo) < 1e-6
    landing = first_flight.landing
    assert abs(line.coords[-1][1] - landing["latitude_deg"]) < 1e-6
    assert abs(line.coords[-1][0] - landing["longitude_deg"]) < 1e-6
    events = list([f for f in placemarks if type(f).__name__ == "Folder"][0].features)
    assert [e.name for e in events][:2] == ["liftoff", "rail_exit"]
    assert len(events) == len(first_flight.events)


def test_the_geojson_read_back_holds_the_track_to_the_bit(first_flight, tmp_path):
    import geojson
    from shapely.geometry import shape

    path = tmp_path / "flight.geojson"
    first_flight.to_geojson(path)
    assert geojson.loads(path.read_text()).is_valid
    # geojson rounds coordinates as it reads; the exact numbers come from the JSON itself.
    collection = json.loads(path.read_text())
    line = collection["features"][0]["geometry"]
    track = first_flight.geodetic_track()
    assert [c[1] for c in line["coordinates"]] == track["latitude_deg"].tolist()
    assert [c[0] for c in line["coordinates"]] == track["longitude_deg"].tolist()
    assert shape(line).geom_type == "LineString"
    apogee = [f for f in collection["features"] if f["properties"].get("kind") == "apogee"][0]
    assert abs(apogee["properties"]["height_above_ground_m"] - first_flight.apogee_m) < 1.0


def test_a_staged_flight_is_drawn_mapped_and_plotted_body_by_body(tmp_path):
    from test_stages import booster_rocket, fly

    rocket = booster_rocket()
    assert {"stage-joint", "stage-name"} <= classes(rocket.draw())
    flight = fly(rocket)
    path = tmp_path / "staged.geojson"
    flight.to_geojson(path)
    lines = [f for f in json.loads(path.read_text())["features"] if f["geometry"]["type"] == "LineString"]
    assert [line["properties"]["body"] for line in lines] == [body["name"] for body in flight.bodies]
    # Each body's line ends where that body landed, by its own latitude and longitude.
    for line, body in zip(lines, flight.bodies):
        longitude_deg, latitude_deg, _ = line["geometry"]["coordinates"][-1]
        assert latitude_deg == pytest.approx(body["landing"]["latitude_deg"], abs=1e-6)
        assert longitude_deg == pytest.approx(body["landing"]["longitude_deg"], abs=1e-6)
    svg = flight.plot("trajectory")
    assert "booster" in svg and "sustainer" in svg


def test_a_runs_pictures_and_maps(run, tmp_path):
    import geojson
    from fastkml import kml
    from shapely.geometry import Point, shape

    for kind in ["landing", "apogee"]:
        root = ET.fromstring(run.plot(kind, tmp_path / f"{kind}.svg"))
        assert root.tag == SVG + "svg"
    landing_texts = [(t.text or "").strip() for t in ET.fromstring(run.plot("landing")).iter(SVG + "text")]
    assert "N" in landing_texts and any(t.endswith(" m") and t[0].isdigit() for t in landing_texts)

    run.to_geojson(tmp_path / "run.geojson")
    assert geojson.loads((tmp_path / "run.geojson").read_text()).is_valid
    collection = json.loads((tmp_path / "run.geojson").read_text())
    points = [f for f in collection["features"] if f["geometry"]["type"] == "Point"]
    polygons = [shape(f["geometry"]) for f in collection["features"] if f["geometry"]["type"] == "Polygon"]
    assert len(points) == run.flown and len(polygons) == 3
    lat, lon = run["landing_latitude_deg"], run["landing_longitude_deg"]
    for feature in points:
        i = feature["properties"]["flight"]
        assert feature["geometry"]["coordinates"][:2] == [lon[i], lat[i]]
    one, two, three = polygons
    assert one.is_valid and two.contains(one) and three.contains(two)
    centre = Point(float(lon.mean()), float(lat.mean()))
    assert one.contains(centre)

    run.to_kml(tmp_path / "run.kml")
    folders = {f.name: f for f in kml.KML.parse(str(tmp_path / "run.kml")).features[0].features}
    landings = list(folders["landings"].features)
    assert len(landings) == run.flown
    for placemark in landings:
        i = int(placemark.name.split()[1])
        lon_i, lat_i = placemark.geometry.coords[0][:2]
        assert abs(lat_i - lat[i]) <= 1e-9 and abs(lon_i - lon[i]) <= 1e-9
    assert len(list(folders["ellipses"].features)) == 3


def test_to_pandas_keeps_every_column_and_its_units(first_flight, run):
    frame = first_flight.to_pandas()
    assert list(frame.columns) == first_flight.columns
    assert frame["height_above_ground_m"].tolist() == first_flight["height_above_ground_m"].tolist()
    table = run.to_pandas()
    assert list(table.columns) == run.columns
    assert table["outcome"].tolist() == run["outcome"].tolist()


@pytest.mark.parametrize("kind,panels", [("altitude_speed", 2), ("trajectory", 3), ("stability", 3), ("drag", 1)])
def test_matplotlib_draws_each_plot_from_the_flights_own_columns(first_flight, kind, panels, tmp_path):
    import matplotlib

    matplotlib.use("Agg")
    path = tmp_path / f"{kind}.png"
    figure = first_flight.plot(kind, path, backend="matplotlib")
    assert len(figure.axes) == panels
    assert path.read_bytes().startswith(b"\x89PNG")
    first = figure.axes[0].lines
    if kind == "altitude_speed":
        line = [line for line in first if line.get_label() == "height"][0]
        assert (line.get_xdata() == first_flight["time_s"]).all()
        assert (line.get_ydata() == first_flight["height_above_ground_m"]).all()
        # The events are marked: a line an event besides the data's.
        assert len(first) == 1 + len(first_flight.events)
    if kind == "trajectory":
        assert (first[0].get_ydata() == first_flight["position_north_m"]).all()
    import matplotlib.pyplot as plt

    plt.close(figure)


def test_matplotlib_draws_each_body_of_a_staged_flight():
    import matplotlib

    matplotlib.use("Agg")
    from test_stages import booster_rocket, fly

    flight = fly(booster_rocket())
    figure = flight.plot("trajectory", backend="matplotlib")
    assert [line.get_label() for line in figure.axes[0].lines] == ["sustainer", "booster"]
    booster = flight.bodies[1]["series"]
    assert (figure.axes[0].lines[1].get_xdata() == booster["position_east_m"]).all()


def test_plot_backends_are_named_and_matplotlibs_absence_says_so(first_flight, monkeypatch):
    with pytest.raises(hpr.HprError, match="a plot's backend is svg or matplotlib, got `png`"):
        first_flight.plot("drag", backend="png")
    assert first_flight.plot("drag", backend="svg").startswith("<svg")
    monkeypatch.setitem(__import__("sys").modules, "matplotlib.pyplot", None)
    with pytest.raises(ImportError, match=r"hpr-sim\[plot\]"):
        first_flight.plot("drag", backend="matplotlib")


def test_a_run_with_progress_shows_a_bar_and_flies_the_same_flights(capsys):
    site = hpr.Environment(32.99, -106.97, 1400.0, wind_speed_m_s=5.0, wind_from_deg=270.0)
    arguments = dict(runs=12, seed=5, wind_sd_fraction=0.2, mass_sd_fraction=0.03)
    quiet = hpr.MonteCarlo(first_rocket(), site, 1.8, **arguments)
    assert capsys.readouterr().err == ""
    shown = hpr.MonteCarlo(first_rocket(), site, 1.8, progress=True, **arguments)
    bar = capsys.readouterr().err
    assert "hpr.MonteCarlo" in bar and "12/12" in bar and "flight" in bar, bar
    assert [x.hex() for x in shown["apogee_m"]] == [x.hex() for x in quiet["apogee_m"]]


def test_progress_needs_tqdm_and_a_whole_run(monkeypatch):
    site = hpr.Environment(32.99, -106.97, 1400.0)
    with pytest.raises(hpr.HprError, match="a slice"):
        hpr.MonteCarlo(first_rocket(), site, 1.8, runs=4, flights=(0, 2), progress=True)
    monkeypatch.setitem(__import__("sys").modules, "tqdm.auto", None)
    with pytest.raises(ImportError, match=r"hpr-sim\[progress\]"):
        hpr.MonteCarlo(first_rocket(), site, 1.8, runs=4, progress=True)


def test_a_staged_runs_maps_put_each_bodys_landings_and_ellipses(tmp_path):
    from test_stages import booster_rocket

    site = hpr.Environment(32.99, -106.97, 1400.0, wind_speed_m_s=5.0, wind_from_deg=270.0)
    run = hpr.MonteCarlo(booster_rocket(), site, 1.8, runs=8, seed=4, inclination_deg=85.0,
                         heading_deg=270.0, wind_sd_fraction=0.3, wind_from_sd_deg=20.0)
    assert {"sustainer.landing_east_m", "booster.landing_east_m", "booster.landing_latitude_deg"} <= set(run.columns)
    assert run["sustainer.landing_east_m"].tolist() == run["landing_east_m"].tolist()
    run.to_geojson(tmp_path / "staged.geojson")
    features = json.loads((tmp_path / "staged.geojson").read_text())["features"]
    for body in ["sustainer", "booster"]:
        points = [f for f in features if f["geometry"]["type"] == "Point" and f["properties"]["body"] == body]
        assert len(points) == run.flown
        lat, lon = run[f"{body}.landing_latitude_deg"], run[f"{body}.landing_longitude_deg"]
        for feature in points:
            i = feature["properties"]["flight"]
            assert feature["geometry"]["coordinates"][:2] == [lon[i], lat[i]]
        sigmas = [f["properties"]["sigma"] for f in features
                  if f["geometry"]["type"] == "Polygon" and f["properties"]["body"] == body]
        assert sigmas == [1, 2, 3]


def test_a_staged_flights_dataframe_holds_every_bodys_rows_named():
    from test_stages import booster_rocket, fly

    flight = fly(booster_rocket())
    frame = flight.to_pandas()
    assert list(frame.columns) == ["body"] + flight.columns
    for body in flight.bodies:
        rows = frame[frame["body"] == body["name"]]
        assert rows["time_s"].tolist() == body["series"]["time_s"].tolist()
        assert rows["height_above_ground_m"].tolist() == body["series"]["height_above_ground_m"].tolist()
    assert len(frame) == sum(len(body["series"]["time_s"]) for body in flight.bodies)


def staged_run():
    from test_stages import booster_rocket

    site = hpr.Environment(32.99, -106.97, 1400.0, wind_speed_m_s=5.0, wind_from_deg=270.0)
    return hpr.MonteCarlo(booster_rocket(), site, 1.8, runs=8, seed=4, inclination_deg=85.0,
                          heading_deg=270.0, wind_sd_fraction=0.3, wind_from_sd_deg=20.0)


def test_a_staged_run_gives_each_bodys_landings_and_ellipses():
    run = staged_run()
    ellipses = run.body_landing_ellipses
    assert [e["body"] for e in ellipses] == ["sustainer", "booster"]
    assert ellipses[0]["ellipses"] == run.landing_ellipses
    assert ellipses[1]["ellipses"] != run.landing_ellipses
    landings = run.landings_by_body()
    for body in landings:
        east = run[f"{body['body']}.landing_east_m"]
        assert body["east_m"].tolist() == [east[i] for i in body["flights"]]
        assert [e["probability"] for e in body["sigma_ellipses"]] == pytest.approx(
            [1 - math.exp(-k * k / 2) for k in (1, 2, 3)], rel=1e-12)
    single = hpr.MonteCarlo(first_rocket(), hpr.Environment(32.99, -106.97, 1400.0), 1.8, runs=4,
                            mass_sd_fraction=0.03)
    assert single.body_landing_ellipses == []
    assert [b["body"] for b in single.landings_by_body()] == ["rocket"]


def test_matplotlib_draws_a_runs_landings_with_their_ellipses_and_its_apogees(run, tmp_path):
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    from matplotlib.patches import Ellipse

    path = tmp_path / "landing.png"
    figure = run.plot("landing", path, backend="matplotlib")
    assert path.read_bytes().startswith(b"\x89PNG")
    axes = figure.axes[0]
    points = [line for line in axes.lines if line.get_label().startswith("rocket:")][0]
    assert points.get_xdata().tolist() == [e for e in run["landing_east_m"] if math.isfinite(e)]
    drawn = [p for p in axes.patches if isinstance(p, Ellipse)]
    sigma = run.landings_by_body()[0]["sigma_ellipses"]
    assert len(drawn) == 3
    for patch, ellipse in zip(drawn, sigma):
        assert patch.center == (ellipse["center_east_m"], ellipse["center_north_m"])
        assert patch.width == 2 * ellipse["semi_major_m"]
    plt.close(figure)
    figure = run.plot("apogee", backend="matplotlib")
    bars = figure.axes[0].patches
    assert sum(bar.get_height() for bar in bars) == run.flown
    plt.close(figure)
    with pytest.raises(hpr.HprError, match="a plot's backend is svg or matplotlib, got `png`"):
        run.plot("apogee", backend="png")
