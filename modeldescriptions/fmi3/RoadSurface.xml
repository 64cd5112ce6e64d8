<?xml version="1.0" encoding="UTF-8"?>
<fmiModelDescription
  fmiVersion="3.0"
  modelName="RoadSurface"
  instantiationToken="{5afd6029-1895-b601-b394-d4f499b4385f}"
  description="Road surface of a test track under the Vehicle&apos;s wheels (lab experiment 6&apos;s road module): friction patches (wet, snow, ice, split-mu), bumps and ramps along the route distance, crossfall; outputs the Vehicle&apos;s road inputs mu_*, zr_*, grade, bank"
  version="0.1.0"
  generationTool="vdcosim fmi2-export 0.1.0"
  variableNamingConvention="structured">
  <CoSimulation
    modelIdentifier="RoadSurface"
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
  </UnitDefinitions>
  <TypeDefinitions>
    <EnumerationType name="Track" description="Test track (route), as the Driver&apos;s: every route starts at the origin heading +x">
      <Item name="Oval" value="1" description="oval, counter-clockwise: straight of straight_length along +x from the origin, left half circle of radius, straight back, left half circle"/>
      <Item name="Figure8" value="2" description="figure eight: circle of radius counter-clockwise (centre (0, radius)), then clockwise (centre (0, -radius))"/>
      <Item name="Straight" value="3" description="straight of straight_length along +x from the origin (continues straight beyond its ends)"/>
      <Item name="Circle" value="4" description="circle of radius, counter-clockwise from the origin, centre (0, radius)"/>
    </EnumerationType>
  </TypeDefinitions>
  <LogCategories>
    <Category name="logEvents" description="Debug: initialization, termination, solver statistics"/>
    <Category name="logCalls" description="Debug: every FMI function call with its arguments"/>
    <Category name="logStatusWarning" description="Warnings (always logged)"/>
    <Category name="logStatusError" description="Errors: the reason of every fmi3Error (always logged)"/>
  </LogCategories>
  <DefaultExperiment startTime="0" stopTime="10" stepSize="0.001"/>
  <ModelVariables>
    <Float64 name="time" valueReference="0" description="Simulation time" causality="independent" variability="continuous" unit="s"/>
    <Enumeration name="track" valueReference="1" description="Test track (set it as the Driver&apos;s)" causality="parameter" variability="fixed" initial="exact" declaredType="Track" start="1"/>
    <Float64 name="straight_length" valueReference="2" description="Length of each straight of the Oval, and of the Straight (&gt; 0; the Oval also takes 0)" causality="parameter" variability="fixed" initial="exact" unit="m" start="200"/>
    <Float64 name="radius" valueReference="3" description="Radius of the Oval&apos;s half circles, of each Figure8 circle and of the Circle (&gt; 0)" causality="parameter" variability="fixed" initial="exact" unit="m" start="50"/>
    <String name="patches" valueReference="4" description="Friction patches along the route, &apos;;&apos;-separated: &quot;&lt;surface&gt; [left|right] S0..S1&quot; with surface dry (1), wet (0.82), snow (0.3), ice (0.1) or mu=X (X &gt;= 0), S0 &lt;= S1 route distances in m; later patches override earlier ones; e.g. &quot;ice left 0..500&quot; (split-mu)" causality="parameter" variability="fixed" initial="exact">
      <Start value=""/>
    </String>
    <String name="bumps" valueReference="5" description="Bumps along the route, &apos;;&apos;-separated: &quot;h=H s=S l=L [left|right]&quot;: a cosine bump of height H (m, negative: a dip) and length L &gt; 0 from route distance S; overlapping bumps add" causality="parameter" variability="fixed" initial="exact">
      <Start value=""/>
    </String>
    <String name="ramps" valueReference="6" description="Ramps along the route, &apos;;&apos;-separated: &quot;g=G s=S l=L&quot;: slope G (rad, |G| &lt; 0.5, positive uphill) from S to S + L (they give the grade, not heights under the wheels)" causality="parameter" variability="fixed" initial="exact">
      <Start value=""/>
    </String>
    <Float64 name="crossfall" valueReference="7" description="Crossfall of the whole road, rad (positive: the left side higher), |.| &lt; 0.5" causality="parameter" variability="fixed" initial="exact" unit="rad" start="0"/>
    <Float64 name="lf" valueReference="8" description="Distance CoG to front axle (set it as the Vehicle&apos;s; start = BMW_5), &gt; 0" causality="parameter" variability="fixed" initial="exact" unit="m" start="1.4875"/>
    <Float64 name="lr" valueReference="9" description="Distance CoG to rear axle, &gt; 0" causality="parameter" variability="fixed" initial="exact" unit="m" start="1.4875"/>
    <Float64 name="track_f" valueReference="10" description="Front track width, &gt; 0" causality="parameter" variability="fixed" initial="exact" unit="m" start="1.605"/>
    <Float64 name="track_r" valueReference="11" description="Rear track width, &gt; 0" causality="parameter" variability="fixed" initial="exact" unit="m" start="1.63"/>
    <Float64 name="Car.x" valueReference="12" description="Global x position of the car&apos;s CoG (the Vehicle&apos;s Car.x)" causality="input" variability="continuous" unit="m" start="0"/>
    <Float64 name="Car.y" valueReference="13" description="Global y position of the CoG (Car.y)" causality="input" variability="continuous" unit="m" start="0"/>
    <Float64 name="Car.Yaw" valueReference="14" description="Heading of the car (Car.Yaw)" causality="input" variability="continuous" unit="rad" start="0"/>
    <Float64 name="mu_fl" valueReference="15" description="Road friction scale under the front left wheel (the Vehicle&apos;s mu_fl)" causality="output" variability="continuous" initial="calculated" unit="1"/>
    <Float64 name="mu_fr" valueReference="16" description="Road friction scale under the front right wheel" causality="output" variability="continuous" initial="calculated" unit="1"/>
    <Float64 name="mu_rl" valueReference="17" description="Road friction scale under the rear left wheel" causality="output" variability="continuous" initial="calculated" unit="1"/>
    <Float64 name="mu_rr" valueReference="18" description="Road friction scale under the rear right wheel" causality="output" variability="continuous" initial="calculated" unit="1"/>
    <Float64 name="zr_fl" valueReference="19" description="Road height under the front left wheel (the Vehicle&apos;s zr_fl)" causality="output" variability="continuous" initial="calculated" unit="m"/>
    <Float64 name="zr_fr" valueReference="20" description="Road height under the front right wheel" causality="output" variability="continuous" initial="calculated" unit="m"/>
    <Float64 name="zr_rl" valueReference="21" description="Road height under the rear left wheel" causality="output" variability="continuous" initial="calculated" unit="m"/>
    <Float64 name="zr_rr" valueReference="22" description="Road height under the rear right wheel" causality="output" variability="continuous" initial="calculated" unit="m"/>
    <Float64 name="grade" valueReference="23" description="Road slope along the car&apos;s x axis (the Vehicle&apos;s grade): atan(tan G cos dpsi + tan c sin dpsi), dpsi = Car.Yaw - route heading" causality="output" variability="continuous" initial="calculated" unit="rad"/>
    <Float64 name="bank" valueReference="24" description="Road slope along the car&apos;s y axis, positive: left side up (the Vehicle&apos;s bank): atan(tan c cos dpsi - tan G sin dpsi)" causality="output" variability="continuous" initial="calculated" unit="rad"/>
    <Float64 name="Road.s" valueReference="25" description="Route distance of the CoG&apos;s projection" causality="output" variability="continuous" initial="calculated" unit="m"/>
    <Float64 name="Road.LatOffset" valueReference="26" description="Lateral offset of the CoG from the route&apos;s centre line (positive: left)" causality="output" variability="continuous" initial="calculated" unit="m"/>
  </ModelVariables>
  <ModelStructure>
    <Output valueReference="15" dependencies="12 13 14"/>
    <Output valueReference="16" dependencies="12 13 14"/>
    <Output valueReference="17" dependencies="12 13 14"/>
    <Output valueReference="18" dependencies="12 13 14"/>
    <Output valueReference="19" dependencies="12 13 14"/>
    <Output valueReference="20" dependencies="12 13 14"/>
    <Output valueReference="21" dependencies="12 13 14"/>
    <Output valueReference="22" dependencies="12 13 14"/>
    <Output valueReference="23" dependencies="12 13 14"/>
    <Output valueReference="24" dependencies="12 13 14"/>
    <Output valueReference="25" dependencies="12 13 14"/>
    <Output valueReference="26" dependencies="12 13 14"/>
    <InitialUnknown valueReference="15"/>
    <InitialUnknown valueReference="16"/>
    <InitialUnknown valueReference="17"/>
    <InitialUnknown valueReference="18"/>
    <InitialUnknown valueReference="19"/>
    <InitialUnknown valueReference="20"/>
    <InitialUnknown valueReference="21"/>
    <InitialUnknown valueReference="22"/>
    <InitialUnknown valueReference="23"/>
    <InitialUnknown valueReference="24"/>
    <InitialUnknown valueReference="25"/>
    <InitialUnknown valueReference="26"/>
  </ModelStructure>
</fmiModelDescription>
