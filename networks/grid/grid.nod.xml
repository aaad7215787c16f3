<?xml version="1.0" encoding="UTF-8"?>
<!-- 2x2 grid: junctions A B (south row), C D (north row), 200 m apart, with 200 m outer arms. -->
<nodes>
    <node id="A" x="0" y="0" type="priority"/>
    <node id="B" x="200" y="0" type="priority"/>
    <node id="C" x="0" y="200" type="priority"/>
    <node id="D" x="200" y="200" type="priority"/>
    <node id="As" x="0" y="-200" type="dead_end"/>
    <node id="Aw" x="-200" y="0" type="dead_end"/>
    <node id="Bs" x="200" y="-200" type="dead_end"/>
    <node id="Be" x="400" y="0" type="dead_end"/>
    <node id="Cn" x="0" y="400" type="dead_end"/>
    <node id="Cw" x="-200" y="200" type="dead_end"/>
    <node id="Dn" x="200" y="400" type="dead_end"/>
    <node id="De" x="400" y="200" type="dead_end"/>
</nodes>
