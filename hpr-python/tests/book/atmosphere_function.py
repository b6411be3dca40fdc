standard = hpr.Environment(32.99, -106.97, 1400.0, wind_speed_m_s=5.0, wind_from_deg=270.0)


def hot_day(height_m):
    """The standard's pressure at every height, 15 K warmer: an 'ISA + 15' day."""
    air = standard.air(height_m)
    return {"temperature_k": air["temperature_k"] + 15.0, "pressure_pa": air["pressure_pa"]}


hot = hpr.Environment(32.99, -106.97, 1400.0, wind_speed_m_s=5.0, wind_from_deg=270.0, atmosphere=hot_day)
pad = {name: environment.air(1400.0) for name, environment in [("standard", standard), ("hot day", hot)]}
for name, air in pad.items():
    print(f"{name:>8}: {air['temperature_k']:.2f} K, {air['density_kg_m3']:.4f} kg/m3, sound {air['speed_of_sound_m_s']:.1f} m/s")
print(f"apogee {hpr.Flight(rocket, standard, 1.8).apogee_m:.1f} m in the standard, {hpr.Flight(rocket, hot, 1.8).apogee_m:.1f} m on the hot day")
