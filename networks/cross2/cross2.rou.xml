<?xml version="1.0" encoding="UTF-8"?>
<!-- Default demand of the cross2 network. Per approach on the N-S road 400 through, 100 left, 100 right veh/h; on the E-W road 250 through, 60 left, 60 right veh/h.
     Vehicle type: SUMO's passenger-car defaults (Krauss model), written out. -->
<routes>
    <vType id="car" vClass="passenger" accel="2.6" decel="4.5" emergencyDecel="9" sigma="0.5" length="5" minGap="2.5" maxSpeed="33.33" width="1.8"/>
    <route id="r_ns" edges="N2C C2S"/>
    <route id="r_ne" edges="N2C C2E"/>
    <route id="r_nw" edges="N2C C2W"/>
    <route id="r_sn" edges="S2C C2N"/>
    <route id="r_sw" edges="S2C C2W"/>
    <route id="r_se" edges="S2C C2E"/>
    <route id="r_ew" edges="E2C C2W"/>
    <route id="r_es" edges="E2C C2S"/>
    <route id="r_en" edges="E2C C2N"/>
    <route id="r_we" edges="W2C C2E"/>
    <route id="r_wn" edges="W2C C2N"/>
    <route id="r_ws" edges="W2C C2S"/>
    <flow id="ns" type="car" route="r_ns" begin="0" end="3600" vehsPerHour="400" departLane="best" departSpeed="max"/>
    <flow id="ne" type="car" route="r_ne" begin="0" end="3600" vehsPerHour="100" departLane="best" departSpeed="max"/>
    <flow id="nw" type="car" route="r_nw" begin="0" end="3600" vehsPerHour="100" departLane="best" departSpeed="max"/>
    <flow id="sn" type="car" route="r_sn" begin="0" end="3600" vehsPerHour="400" departLane="best" departSpeed="max"/>
    <flow id="sw" type="car" route="r_sw" begin="0" end="3600" vehsPerHour="100" departLane="best" departSpeed="max"/>
    <flow id="se" type="car" route="r_se" begin="0" end="3600" vehsPerHour="100" departLane="best" departSpeed="max"/>
    <flow id="ew" type="car" route="r_ew" begin="0" end="3600" vehsPerHour="250" departLane="best" departSpeed="max"/>
    <flow id="es" type="car" route="r_es" begin="0" end="3600" vehsPerHour="60" departLane="best" departSpeed="max"/>
    <flow id="en" type="car" route="r_en" begin="0" end="3600" vehsPerHour="60" departLane="best" departSpeed="max"/>
    <flow id="we" type="car" route="r_we" begin="0" end="3600" vehsPerHour="250" departLane="best" departSpeed="max"/>
    <flow id="wn" type="car" route="r_wn" begin="0" end="3600" vehsPerHour="60" departLane="best" departSpeed="max"/>
    <flow id="ws" type="car" route="r_ws" begin="0" end="3600" vehsPerHour="60" departLane="best" departSpeed="max"/>
</routes>
