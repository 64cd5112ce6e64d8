<?xml version="1.0" encoding="UTF-8"?>
<fmiModelDescription
  fmiVersion="3.0"
  modelName="Driver"
  instantiationToken="{500465e8-f9ff-579d-c0c7-2bde427ea029}"
  description="CarMaker-style driver (lab experiments 6-9): follows an Oval, Figure8, Straight or Circle route by pure pursuit and runs mini-maneuver steps (maneuver string) with a PI speed controller on throttle and brake"
  version="0.1.0"
  generationTool="vdcosim fmi2-export 0.1.0"
  variableNamingConvention="structured">
  <CoSimulation
    modelIdentifier="Driver"
    needsExecutionTool="false"
    canBeInstantiatedOnlyOncePerProcess="false"
    canGetAndSetFMUState="true"
    canSerializeFMUState="true"
    providesDirectionalDerivatives="false"
    providesAdjointDerivatives="false"
    providesPerElementDependencies="false"
    canHandleVariableCommunicationStepSize="true"
    maxOutputDerivativeOrder="0"
    providesIntermediateUpdate="false"
    mightReturnEarlyFromDoStep="false"
    canReturnEarlyAfterIntermediateUpdate="false"
    hasEventMode="false"
    providesEvaluateDiscreteStates="false"/>
  <UnitDefinitions>
    <Unit name="s">
      <BaseUnit s="1"/>
    </Unit>
    <Unit name="m">
      <BaseUnit m="1"/>
    </Unit>
    <Unit name="rad">
      <BaseUnit rad="1"/>
    </Unit>
    <Unit name="1">
      <BaseUnit/>
    </Unit>
    <Unit name="m/s">
      <BaseUnit m="1" s="-1"/>
    </Unit>
  </UnitDefinitions>
  <TypeDefinitions>
    <EnumerationType name="Track" description="Test track (route). Every route starts at the origin heading +x: set the Vehicle&apos;s x0 = y0 = yaw0 = 0">
      <Item name="Oval" value="1" description="oval, counter-clockwise: straight of straight_length along +x from the origin, left half circle of radius, straight back, left half circle; lap 2 straight_length + 2 pi radius"/>
      <Item name="Figure8" value="2" description="figure eight: circle of radius counter-clockwise (centre (0, radius)), then clockwise (centre (0, -radius)), tangent at the origin (the crossing); lap 4 pi radius"/>
      <Item name="Straight" value="3" description="straight of straight_length along +x from the origin (continues straight beyond its ends)"/>
      <Item name="Circle" value="4" description="circle of radius, counter-clockwise from the origin, centre (0, radius); lap 2 pi radius"/>
    </EnumerationType>
  </TypeDefinitions>
  <LogCategories>
    <Category name="logEvents" description="Debug: initialization, termination, solver statistics"/>
    <Category name="logCalls" description="Debug: every FMI function call with its arguments"/>
    <Category name="logStatusWarning" description="Warnings (always logged)"/>
    <Category name="logStatusError" description="Errors: the reason of every fmi3Error (always logged)"/>
  </LogCategories>
  <DefaultExperiment startTime="0" stopTime="30" stepSize="0.001"/>
  <ModelVariables>
    <Float64 name="time" valueReference="0" description="Simulation time" causality="independent" variability="continuous" unit="s"/>
    <Enumeration name="track" valueReference="1" description="Test track to follow; every route starts at the origin heading +x" causality="parameter" variability="fixed" initial="exact" declaredType="Track" start="1"/>
    <Float64 name="straight_length" valueReference="2" description="Length of each straight of the Oval, and of the Straight (&gt; 0; the Oval also takes 0 = a circle)" causality="parameter" variability="fixed" initial="exact" unit="m" start="200"/>
    <Float64 name="radius" valueReference="3" description="Radius of the Oval&apos;s half circles, of each Figure8 circle and of the Circle (&gt; 0)" causality="parameter" variability="fixed" initial="exact" unit="m" start="50"/>
    <String name="maneuver" valueReference="4" description="Mini-maneuver steps (default: hold 20 m/s on the route), e.g. &quot;v=20 until t&gt;=15; brake=1 until v&lt;=0.01&quot; (grammar in the documentation: per step v=, v+=, throttle=, brake=, steer=, steer_sine=A@F, follow; end: until t|s|v &gt;=|&lt;= X, for X s, for X m)" causality="parameter" variability="fixed" initial="exact">
      <Start value="v=20"/>
    </String>
    <Boolean name="stop_at_end" valueReference="5" description="End the simulation (fmi2Discard with the terminated status, as a CarMaker TestRun ends) when the last step is done; false: hold the brake fully pressed and keep following the route" causality="parameter" variability="fixed" initial="exact" start="true"/>
    <Float64 name="wheelbase" valueReference="6" description="Wheelbase of the car, for pure pursuit: steer = atan(wheelbase * curvature) (&gt; 0)" causality="parameter" variability="fixed" initial="exact" unit="m" start="2.7"/>
    <Float64 name="lr" valueReference="7" description="Distance from the CoG (Car.x, Car.y) back to the rear axle, the pure-pursuit reference point (0 &lt;= lr &lt;= wheelbase)" causality="parameter" variability="fixed" initial="exact" unit="m" start="1.4"/>
    <Float64 name="preview_time" valueReference="8" description="Preview time: the pursued route point is max(preview_min, Car.v * preview_time) ahead of the CoG&apos;s projection (&gt;= 0)" causality="parameter" variability="tunable" initial="exact" unit="s" start="0.5"/>
    <Float64 name="preview_min" valueReference="9" description="Shortest preview distance (&gt; 0)" causality="parameter" variability="tunable" initial="exact" unit="m" start="4"/>
    <Float64 name="steer_max" valueReference="10" description="Largest road-wheel angle the driver commands, |steer| &lt;= steer_max (0 &lt; steer_max &lt; pi/2)" causality="parameter" variability="tunable" initial="exact" unit="rad" start="0.6"/>
    <Float64 name="kp" valueReference="11" description="Proportional gain of the speed controller: pedal per m/s of speed error (&gt;= 0)" causality="parameter" variability="tunable" initial="exact" start="0.3"/>
    <Float64 name="ki" valueReference="12" description="Integral gain of the speed controller: pedal per m of integrated speed error (&gt;= 0)" causality="parameter" variability="tunable" initial="exact" start="0.1"/>
    <Float64 name="deadband" valueReference="13" description="Dead band of the speed controller output u: |u| &lt;= deadband presses no pedal (0 &lt;= deadband &lt; 1)" causality="parameter" variability="tunable" initial="exact" unit="1" start="0.01"/>
    <Float64 name="route_length" valueReference="14" description="Length of one lap of the route (of the route, for the Straight)" causality="calculatedParameter" variability="fixed" initial="calculated" unit="m"/>
    <Float64 name="Car.x" valueReference="15" description="Global x of the car&apos;s CoG (Vehicle output Car.x)" causality="input" variability="continuous" unit="m" start="0"/>
    <Float64 name="Car.y" valueReference="16" description="Global y of the car&apos;s CoG (Vehicle output Car.y)" causality="input" variability="continuous" unit="m" start="0"/>
    <Float64 name="Car.Yaw" valueReference="17" description="Yaw angle of the car (Vehicle output Car.Yaw), from +x counter-clockwise" causality="input" variability="continuous" unit="rad" start="0"/>
    <Float64 name="Car.v" valueReference="18" description="Speed of the car (Vehicle output Car.v)" causality="input" variability="continuous" unit="m/s" start="0"/>
    <Float64 name="steer" valueReference="19" description="Front road-wheel angle (positive = left) for the Vehicle&apos;s input steer" causality="output" variability="continuous" initial="calculated" unit="rad"/>
    <Float64 name="throttle" valueReference="20" description="Gas pedal 0..1 (never &gt; 0 together with brake)" causality="output" variability="continuous" initial="calculated" unit="1"/>
    <Float64 name="brake" valueReference="21" description="Brake pedal 0..1 (never &gt; 0 together with throttle)" causality="output" variability="continuous" initial="calculated" unit="1"/>
    <Int32 name="DM.Step" valueReference="22" description="Current maneuver step, 1-based; 0 = maneuver done" causality="output" variability="discrete" initial="calculated"/>
    <Float64 name="DM.s" valueReference="23" description="Arc length of the CoG&apos;s projection on the route, from the route start, counting laps" causality="output" variability="continuous" initial="calculated" unit="m"/>
    <Float64 name="DM.LatErr" valueReference="24" description="Lateral deviation of the CoG from the route, positive = left of the direction of travel" causality="output" variability="continuous" initial="calculated" unit="m"/>
    <Float64 name="DM.vTarget" valueReference="25" description="Target speed of the current step (v=, v+= or held); 0 in pedal steps and when done" causality="output" variability="continuous" initial="calculated" unit="m/s"/>
  </ModelVariables>
  <ModelStructure>
    <Output valueReference="19" dependencies="15 16 17 18"/>
    <Output valueReference="20" dependencies="18"/>
    <Output valueReference="21" dependencies="18"/>
    <Output valueReference="22" dependencies=""/>
    <Output valueReference="23" dependencies="15 16"/>
    <Output valueReference="24" dependencies="15 16"/>
    <Output valueReference="25" dependencies=""/>
    <InitialUnknown valueReference="14"/>
    <InitialUnknown valueReference="19"/>
    <InitialUnknown valueReference="20"/>
    <InitialUnknown valueReference="21"/>
    <InitialUnknown valueReference="22"/>
    <InitialUnknown valueReference="23"/>
    <InitialUnknown valueReference="24"/>
    <InitialUnknown valueReference="25"/>
  </ModelStructure>
</fmiModelDescription>
