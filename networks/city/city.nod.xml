<?xml version="1.0" encoding="UTF-8"?>
<!-- 4x4 city grid: junctions A1..D4 (columns A-D west to east, rows 1-4 south to north), 200 m apart,
     with 200 m feeder arms to dead ends (A1w west of A1, D1e east of D1, A1s south of A1, A4n north of A4, ...). -->
<nodes>
    <node id="A1" x="0" y="0" type="priority"/>
    <node id="B1" x="200" y="0" type="priority"/>
    <node id="C1" x="400" y="0" type="priority"/>
    <node id="D1" x="600" y="0" type="priority"/>
    <node id="A2" x="0" y="200" type="priority"/>
    <node id="B2" x="200" y="200" type="priority"/>
    <node id="C2" x="400" y="200" type="priority"/>
    <node id="D2" x="600" y="200" type="priority"/>
    <node id="A3" x="0" y="400" type="priority"/>
    <node id="B3" x="200" y="400" type="priority"/>
    <node id="C3" x="400" y="400" type="priority"/>
    <node id="D3" x="600" y="400" type="priority"/>
    <node id="A4" x="0" y="600" type="priority"/>
    <node id="B4" x="200" y="600" type="priority"/>
    <node id="C4" x="400" y="600" type="priority"/>
    <node id="D4" x="600" y="600" type="priority"/>
    <node id="A1s" x="0" y="-200" type="dead_end"/>
    <node id="A4n" x="0" y="800" type="dead_end"/>
    <node id="B1s" x="200" y="-200" type="dead_end"/>
    <node id="B4n" x="200" y="800" type="dead_end"/>
    <node id="C1s" x="400" y="-200" type="dead_end"/>
    <node id="C4n" x="400" y="800" type="dead_end"/>
    <node id="D1s" x="600" y="-200" type="dead_end"/>
    <node id="D4n" x="600" y="800" type="dead_end"/>
    <node id="A1w" x="-200" y="0" type="dead_end"/>
    <node id="D1e" x="800" y="0" type="dead_end"/>
    <node id="A2w" x="-200" y="200" type="dead_end"/>
    <node id="D2e" x="800" y="200" type="dead_end"/>
    <node id="A3w" x="-200" y="400" type="dead_end"/>
    <node id="D3e" x="800" y="400" type="dead_end"/>
    <node id="A4w" x="-200" y="600" type="dead_end"/>
    <node id="D4e" x="800" y="600" type="dead_end"/>
</nodes>
