<!-- Round-trip benchmark of ril_interpreter_node (docs/benchmarks.md):
     roslaunch ril_interpreter roundtrip_bench.launch [count:=1000] [warmup:=50]
     The bench node publishes routes on /ril/route one at a time, waits for each SymbolicRoute
     on /ril/symbolic_route, prints median/p90/p99/max and exits, which ends the launch. -->
<launch>
  <arg name="count" default="1000"/>
  <arg name="warmup" default="50"/>
  <arg name="timeout" default="2.0"/>
  <group ns="ril">
    <node pkg="ril_interpreter" type="ril_interpreter_node" name="ril_interpreter_node"
          output="screen"/>
    <node pkg="ril_interpreter" type="roundtrip_bench_node" name="roundtrip_bench"
          required="true" output="screen">
      <param name="count" value="$(arg count)"/>
      <param name="warmup" value="$(arg warmup)"/>
      <param name="timeout" value="$(arg timeout)"/>
    </node>
  </group>
</launch>
