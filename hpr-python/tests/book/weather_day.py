import hpr

calisto = hpr.Rocket.from_file("validation/designs/rocketpy-calisto-tests-motor-at-minus-1.373.json")
calisto.add_parachute("drogue", cd_s_m2=1.0, lag_s=1.5)
calisto.add_parachute("main", cd_s_m2=10.0, trigger="altitude", altitude_m=800.0, lag_s=1.5)

# Bella Lui's launch day, 2020-02-22 at 13:00 UTC, from its ERA5 file.
era5 = "../shared/data/rocketpy/data/weather/bella_lui_weather_data_ERA5.nc"
day = hpr.Environment(47.213476, 9.003336, 407.0, weather=era5, time="2020-02-22T13:00Z")
standard = hpr.Environment(47.213476, 9.003336, 407.0)
print(day.atmosphere)
for height_m in [500.0, 1500.0, 3000.0]:
    air, usual = day.air(height_m), standard.air(height_m)
    print(
        f"{height_m:6.0f} m: {air['temperature_k']:.1f} K, {air['density_kg_m3']:.4f} kg/m3 "
        f"({100 * (air['density_kg_m3'] / usual['density_kg_m3'] - 1):+.1f}% on the standard's)"
    )
flight = hpr.Flight(calisto, day, 5.2, inclination_deg=85.0)
calm_standard = hpr.Flight(calisto, standard, 5.2, inclination_deg=85.0)
landing = flight.landing
print(f"apogee {flight.apogee_m:.0f} m (the standard atmosphere in calm air: {calm_standard.apogee_m:.0f} m)")
print(f"lands {landing['distance_m']:.0f} m from the pad, {landing['east_m']:.0f} m east and {landing['north_m']:.0f} m north")
