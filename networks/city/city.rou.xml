<?xml version="1.0" encoding="UTF-8"?>
<!-- Default demand of the city network, 3920 veh/h in all. Along each arterial 300 veh/h per direction
     straight through its four junctions, along each side street 90; from every arterial end 60 veh/h
     that turn at the second arterial junction they meet (four of these flows to the left, four to the right);
     from every side-street end 40 veh/h that turn onto an arterial and leave by the far side street.
     Vehicle type: SUMO's passenger-car defaults (Krauss model), written out. -->
<routes>
    <vType id="car" vClass="passenger" accel="2.6" decel="4.5" emergencyDecel="9" sigma="0.5" length="5" minGap="2.5" maxSpeed="33.33" width="1.8"/>
    <route id="r_row1_we" edges="A1w-A1 A1-B1 B1-C1 C1-D1 D1-D1e"/>
    <route id="r_row1_ew" edges="D1e-D1 D1-C1 C1-B1 B1-A1 A1-A1w"/>
    <route id="r_row2_we" edges="A2w-A2 A2-B2 B2-C2 C2-D2 D2-D2e"/>
    <route id="r_row2_ew" edges="D2e-D2 D2-C2 C2-B2 B2-A2 A2-A2w"/>
    <route id="r_row3_we" edges="A3w-A3 A3-B3 B3-C3 C3-D3 D3-D3e"/>
    <route id="r_row3_ew" edges="D3e-D3 D3-C3 C3-B3 B3-A3 A3-A3w"/>
    <route id="r_row4_we" edges="A4w-A4 A4-B4 B4-C4 C4-D4 D4-D4e"/>
    <route id="r_row4_ew" edges="D4e-D4 D4-C4 C4-B4 B4-A4 A4-A4w"/>
    <route id="r_colA_sn" edges="A1s-A1 A1-A2 A2-A3 A3-A4 A4-A4n"/>
    <route id="r_colA_ns" edges="A4n-A4 A4-A3 A3-A2 A2-A1 A1-A1s"/>
    <route id="r_colB_sn" edges="B1s-B1 B1-B2 B2-B3 B3-B4 B4-B4n"/>
    <route id="r_colB_ns" edges="B4n-B4 B4-B3 B3-B2 B2-B1 B1-B1s"/>
    <route id="r_colC_sn" edges="C1s-C1 C1-C2 C2-C3 C3-C4 C4-C4n"/>
    <route id="r_colC_ns" edges="C4n-C4 C4-C3 C3-C2 C2-C1 C1-C1s"/>
    <route id="r_colD_sn" edges="D1s-D1 D1-D2 D2-D3 D3-D4 D4-D4n"/>
    <route id="r_colD_ns" edges="D4n-D4 D4-D3 D3-D2 D2-D1 D1-D1s"/>
    <route id="r_row2_we_left" edges="A2w-A2 A2-B2 B2-C2 C2-C3 C3-C4 C4-C4n"/>
    <route id="r_row3_we_right" edges="A3w-A3 A3-B3 B3-C3 C3-C2 C2-C1 C1-C1s"/>
    <route id="r_row2_ew_left" edges="D2e-D2 D2-C2 C2-B2 B2-B1 B1-B1s"/>
    <route id="r_row3_ew_right" edges="D3e-D3 D3-C3 C3-B3 B3-B4 B4-B4n"/>
    <route id="r_colB_sn_right" edges="B1s-B1 B1-B2 B2-B3 B3-C3 C3-D3 D3-D3e"/>
    <route id="r_colC_sn_left" edges="C1s-C1 C1-C2 C2-C3 C3-B3 B3-A3 A3-A3w"/>
    <route id="r_colB_ns_left" edges="B4n-B4 B4-B3 B3-B2 B2-C2 C2-D2 D2-D2e"/>
    <route id="r_colC_ns_right" edges="C4n-C4 C4-C3 C3-C2 C2-B2 B2-A2 A2-A2w"/>
    <route id="r_row1_we_to_colB" edges="A1w-A1 A1-B1 B1-B2 B2-B3 B3-B4 B4-B4n"/>
    <route id="r_row4_ew_to_colC" edges="D4e-D4 D4-C4 C4-C3 C3-C2 C2-C1 C1-C1s"/>
    <route id="r_row1_ew_to_colC" edges="D1e-D1 D1-C1 C1-C2 C2-C3 C3-C4 C4-C4n"/>
    <route id="r_row4_we_to_colB" edges="A4w-A4 A4-B4 B4-B3 B3-B2 B2-B1 B1-B1s"/>
    <route id="r_colA_sn_to_row2" edges="A1s-A1 A1-A2 A2-B2 B2-C2 C2-D2 D2-D3 D3-D4 D4-D4n"/>
    <route id="r_colD_ns_to_row3" edges="D4n-D4 D4-D3 D3-C3 C3-B3 B3-A3 A3-A2 A2-A1 A1-A1s"/>
    <route id="r_colD_sn_to_row2" edges="D1s-D1 D1-D2 D2-C2 C2-B2 B2-A2 A2-A3 A3-A4 A4-A4n"/>
    <route id="r_colA_ns_to_row3" edges="A4n-A4 A4-A3 A3-B3 B3-C3 C3-D3 D3-D2 D2-D1 D1-D1s"/>
    <flow id="row1_we" type="car" route="r_row1_we" begin="0" end="3600" vehsPerHour="90" departLane="best" departSpeed="max"/>
    <flow id="row1_ew" type="car" route="r_row1_ew" begin="0" end="3600" vehsPerHour="90" departLane="best" departSpeed="max"/>
    <flow id="row2_we" type="car" route="r_row2_we" begin="0" end="3600" vehsPerHour="300" departLane="best" departSpeed="max"/>
    <flow id="row2_ew" type="car" route="r_row2_ew" begin="0" end="3600" vehsPerHour="300" departLane="best" departSpeed="max"/>
    <flow id="row3_we" type="car" route="r_row3_we" begin="0" end="3600" vehsPerHour="300" departLane="best" departSpeed="max"/>
    <flow id="row3_ew" type="car" route="r_row3_ew" begin="0" end="3600" vehsPerHour="300" departLane="best" departSpeed="max"/>
    <flow id="row4_we" type="car" route="r_row4_we" begin="0" end="3600" vehsPerHour="90" departLane="best" departSpeed="max"/>
    <flow id="row4_ew" type="car" route="r_row4_ew" begin="0" end="3600" vehsPerHour="90" departLane="best" departSpeed="max"/>
    <flow id="colA_sn" type="car" route="r_colA_sn" begin="0" end="3600" vehsPerHour="90" departLane="best" departSpeed="max"/>
    <flow id="colA_ns" type="car" route="r_colA_ns" begin="0" end="3600" vehsPerHour="90" departLane="best" departSpeed="max"/>
    <flow id="colB_sn" type="car" route="r_colB_sn" begin="0" end="3600" vehsPerHour="300" departLane="best" departSpeed="max"/>
    <flow id="colB_ns" type="car" route="r_colB_ns" begin="0" end="3600" vehsPerHour="300" departLane="best" departSpeed="max"/>
    <flow id="colC_sn" type="car" route="r_colC_sn" begin="0" end="3600" vehsPerHour="300" departLane="best" departSpeed="max"/>
    <flow id="colC_ns" type="car" route="r_colC_ns" begin="0" end="3600" vehsPerHour="300" departLane="best" departSpeed="max"/>
    <flow id="colD_sn" type="car" route="r_colD_sn" begin="0" end="3600" vehsPerHour="90" departLane="best" departSpeed="max"/>
    <flow id="colD_ns" type="car" route="r_colD_ns" begin="0" end="3600" vehsPerHour="90" departLane="best" departSpeed="max"/>
    <flow id="row2_we_left" type="car" route="r_row2_we_left" begin="0" end="3600" vehsPerHour="60" departLane="best" departSpeed="max"/>
    <flow id="row3_we_right" type="car" route="r_row3_we_right" begin="0" end="3600" vehsPerHour="60" departLane="best" departSpeed="max"/>
    <flow id="row2_ew_left" type="car" route="r_row2_ew_left" begin="0" end="3600" vehsPerHour="60" departLane="best" departSpeed="max"/>
    <flow id="row3_ew_right" type="car" route="r_row3_ew_right" begin="0" end="3600" vehsPerHour="60" departLane="best" departSpeed="max"/>
    <flow id="colB_sn_right" type="car" route="r_colB_sn_right" begin="0" end="3600" vehsPerHour="60" departLane="best" departSpeed="max"/>
    <flow id="colC_sn_left" type="car" route="r_colC_sn_left" begin="0" end="3600" vehsPerHour="60" departLane="best" departSpeed="max"/>
    <flow id="colB_ns_left" type="car" route="r_colB_ns_left" begin="0" end="3600" vehsPerHour="60" departLane="best" departSpeed="max"/>
    <flow id="colC_ns_right" type="car" route="r_colC_ns_right" begin="0" end="3600" vehsPerHour="60" departLane="best" departSpeed="max"/>
    <flow id="row1_we_to_colB" type="car" route="r_row1_we_to_colB" begin="0" end="3600" vehsPerHour="40" departLane="best" departSpeed="max"/>
    <flow id="row4_ew_to_colC" type="car" route="r_row4_ew_to_colC" begin="0" end="3600" vehsPerHour="40" departLane="best" departSpeed="max"/>
    <flow id="row1_ew_to_colC" type="car" route="r_row1_ew_to_colC" begin="0" end="3600" vehsPerHour="40" departLane="best" departSpeed="max"/>
    <flow id="row4_we_to_colB" type="car" route="r_row4_we_to_colB" begin="0" end="3600" vehsPerHour="40" departLane="best" departSpeed="max"/>
    <flow id="colA_sn_to_row2" type="car" route="r_colA_sn_to_row2" begin="0" end="3600" vehsPerHour="40" departLane="best" departSpeed="max"/>
    <flow id="colD_ns_to_row3" type="car" route="r_colD_ns_to_row3" begin="0" end="3600" vehsPerHour="40" departLane="best" departSpeed="max"/>
    <flow id="colD_sn_to_row2" type="car" route="r_colD_sn_to_row2" begin="0" end="3600" vehsPerHour="40" departLane="best" departSpeed="max"/>
    <flow id="colA_ns_to_row3" type="car" route="r_colA_ns_to_row3" begin="0" end="3600" vehsPerHour="40" departLane="best" departSpeed="max"/>
</routes>
