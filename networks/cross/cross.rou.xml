<?xml version="1.0" encoding="UTF-8"?>
<!-- Default demand of the cross network. Through traffic only: 600 veh/h per direction N-S, 400 veh/h per direction E-W (DESIGN.md 6.1).
     Vehicle type: SUMO's passenger-car defaults (Krauss model), written out. -->
<routes>
    <vType id="car" vClass="passenger" accel="2.6" decel="4.5" emergencyDecel="9" sigma="0.5" length="5" minGap="2.5" maxSpeed="33.33" width="1.8"/>
    <route id="r_ns" edges="N2C C2S"/>
    <route id="r_sn" edges="S2C C2N"/>
    <route id="r_ew" edges="E2C C2W"/>
    <route id="r_we" edges="W2C C2E"/>
    <flow id="ns" type="car" route="r_ns" begin="0" end="3600" vehsPerHour="600" departLane="best" departSpeed="max"/>
    <flow id="sn" type="car" route="r_sn" begin="0" end="3600" vehsPerHour="600" departLane="best" departSpeed="max"/>
    <flow id="ew" type="car" route="r_ew" begin="0" end="3600" vehsPerHour="400" departLane="best" departSpeed="max"/>
    <flow id="we" type="car" route="r_we" begin="0" end="3600" vehsPerHour="400" departLane="best" departSpeed="max"/>
</routes>
