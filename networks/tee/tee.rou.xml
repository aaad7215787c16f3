<?xml version="1.0" encoding="UTF-8"?>
<!-- Default demand of the tee network. Main road 400 veh/h per direction W-E, 100 veh/h turning into the side road from each side; 150 veh/h from the side road to each side.
     Vehicle type: SUMO's passenger-car defaults (Krauss model), written out. -->
<routes>
    <vType id="car" vClass="passenger" accel="2.6" decel="4.5" emergencyDecel="9" sigma="0.5" length="5" minGap="2.5" maxSpeed="33.33" width="1.8"/>
    <route id="r_we" edges="W2C C2E"/>
    <route id="r_ew" edges="E2C C2W"/>
    <route id="r_ws" edges="W2C C2S"/>
    <route id="r_es" edges="E2C C2S"/>
    <route id="r_se" edges="S2C C2E"/>
    <route id="r_sw" edges="S2C C2W"/>
    <flow id="we" type="car" route="r_we" begin="0" end="3600" vehsPerHour="400" departLane="best" departSpeed="max"/>
    <flow id="ew" type="car" route="r_ew" begin="0" end="3600" vehsPerHour="400" departLane="best" departSpeed="max"/>
    <flow id="ws" type="car" route="r_ws" begin="0" end="3600" vehsPerHour="100" departLane="best" departSpeed="max"/>
    <flow id="es" type="car" route="r_es" begin="0" end="3600" vehsPerHour="100" departLane="best" departSpeed="max"/>
    <flow id="se" type="car" route="r_se" begin="0" end="3600" vehsPerHour="150" departLane="best" departSpeed="max"/>
    <flow id="sw" type="car" route="r_sw" begin="0" end="3600" vehsPerHour="150" departLane="best" departSpeed="max"/>
</routes>
