import hpr

environment = hpr.Environment(32.99, -106.97, 1400.0, wind_speed_m_s=5.0, wind_from_deg=270.0)

rocket = hpr.Rocket("My 54 mm rocket on a booster", 0.0563)
rocket.add_nose("ogive", 0.22, "abs", wall_m=0.0015)
rocket.add_tube(0.9, 0.00115, "kraft_phenolic")
rocket.add_motor_tube(0.2, 0.029, 0.001, "kraft_phenolic", overhang_m=0.005)
rocket.add_fins(
    3,
    root_chord_m=0.1,
    tip_chord_m=0.04,
    span_m=0.045,
    sweep_m=0.05,
    thickness_m=0.003175,
    material="birch_plywood",
    cross_section="rounded",
)
rocket.add_mass(0.2, position="top", offset_m=0.07, name="recovery bay")
# The sustainer's motor lights when the booster's burns out.
rocket.set_motor(hpr.Motor.from_catalog("H54", delay_s=10.0), ignition="burnout_below")
rocket.add_parachute("parachute", diameter_m=0.9, trigger="motor_delay")

# Everything from here on is the booster, which drops away when the sustainer lights.
rocket.add_stage("booster")
rocket.add_tube(0.5, 0.00115, "kraft_phenolic")
rocket.add_motor_tube(0.2, 0.029, 0.001, "kraft_phenolic", overhang_m=0.005)
rocket.add_fins(
    3,
    root_chord_m=0.12,
    tip_chord_m=0.05,
    span_m=0.055,
    sweep_m=0.06,
    thickness_m=0.003175,
    material="birch_plywood",
    cross_section="rounded",
)
rocket.set_motor(hpr.Motor.from_catalog("H54"))
rocket.add_parachute("booster chute", diameter_m=0.6, trigger="apogee")
rocket.separate("booster", at="upper_ignition")

flight = hpr.Flight(rocket, environment, 1.8, inclination_deg=85.0, heading_deg=270.0)
for body in flight.bodies:
    s = body["summary"]
    landing = body["landing"]
    when = "stays on top" if body["separation_time_s"] is None else f"drops at {body['separation_time_s']:.2f} s"
    print(
        f"{body['name']:<9} {when:<15} apogee {s['apogee_m']:6.1f} m, "
        f"lands {landing['distance_m']:4.0f} m away at {landing['time_s']:5.1f} s"
    )
print(f"The flight's own landing is the {flight.landing['body']}'s")
