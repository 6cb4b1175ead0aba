"""Settings under which the insect cannot hold itself up (a helper module, no tests).

Limp legs, no height feedback, and the thesis's feed-forward m_B g of (4.9), which misses the
legs' 9 % of the weight: the body sinks until the run ends as a fall, within a second.
"""

LIMP = dict(
    height_kp=0.0,
    height_kd=0.0,
    height_ki=0.0,
    leg_kp=0.0,
    leg_kd=0.0,
    body_feedforward="thesis",
    body_mass_model="body",
)
