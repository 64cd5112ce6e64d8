<?xml version="1.0" encoding="UTF-8"?>
<fmiModelDescription
  fmiVersion="3.0"
  modelName="SuspensionController"
  instantiationToken="{4f37de7c-277a-2c09-ecfa-ba8c9ef2ae84}"
  description="Full-state feedback Fc = -K x for the active suspension (lab experiment 10): K off, manual, by pole placement or by LQR on the design model; K and the closed-loop poles as calculated parameters"
  version="0.1.0"
  generationTool="vdcosim fmi2-export 0.1.0"
  variableNamingConvention="structured">
  <CoSimulation
    modelIdentifier="SuspensionController"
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
    <Unit name="kg">
      <BaseUnit kg="1"/>
    </Unit>
    <Unit name="N/m">
      <BaseUnit kg="1" s="-2"/>
    </Unit>
    <Unit name="N.s/m">
      <BaseUnit kg="1" s="-1"/>
    </Unit>
    <Unit name="1">
      <BaseUnit/>
    </Unit>
    <Unit name="rad/s">
      <BaseUnit s="-1" rad="1"/>
    </Unit>
    <Unit name="N">
      <BaseUnit kg="1" m="1" s="-2"/>
    </Unit>
    <Unit name="m">
      <BaseUnit m="1"/>
    </Unit>
    <Unit name="m/s">
      <BaseUnit m="1" s="-1"/>
    </Unit>
  </UnitDefinitions>
  <TypeDefinitions>
    <EnumerationType name="ControlMode" description="How the feedback gain K is chosen">
      <Item name="Off" value="1" description="no control: Fc = 0 (the passive suspension)"/>
      <Item name="ManualGain" value="2" description="K = (K1_manual, K2_manual, K3_manual, K4_manual)"/>
      <Item name="PolePlacement" value="3" description="K places the closed-loop poles of the design model at p1..p4 (Ackermann on a scaled model)"/>
      <Item name="LQR" value="4" description="K minimises the integral of x&apos;Qx + R Fc^2 with Q = diag(q1..q4) (continuous algebraic Riccati equation)"/>
    </EnumerationType>
  </TypeDefinitions>
  <LogCategories>
    <Category name="logEvents" description="Debug: initialization, termination, solver statistics"/>
    <Category name="logCalls" description="Debug: every FMI function call with its arguments"/>
    <Category name="logStatusWarning" description="Warnings (always logged)"/>
    <Category name="logStatusError" description="Errors: the reason of every fmi3Error (always logged)"/>
  </LogCategories>
  <DefaultExperiment startTime="0" stopTime="5" stepSize="0.001"/>
  <ModelVariables>
    <Float64 name="time" valueReference="0" description="Simulation time" causality="independent" variability="continuous" unit="s"/>
    <Enumeration name="mode" valueReference="1" description="How the feedback gain K is chosen" causality="parameter" variability="fixed" initial="exact" declaredType="ControlMode" start="4"/>
    <Float64 name="Ms" valueReference="2" description="Design model: sprung mass (as the ActiveSuspension plant&apos;s Ms)" causality="parameter" variability="fixed" initial="exact" unit="kg" start="2.45"/>
    <Float64 name="Mus" valueReference="3" description="Design model: unsprung mass" causality="parameter" variability="fixed" initial="exact" unit="kg" start="1"/>
    <Float64 name="Ks" valueReference="4" description="Design model: suspension stiffness" causality="parameter" variability="fixed" initial="exact" unit="N/m" start="900"/>
    <Float64 name="Kus" valueReference="5" description="Design model: tyre stiffness" causality="parameter" variability="fixed" initial="exact" unit="N/m" start="2500"/>
    <Float64 name="Bs" valueReference="6" description="Design model: suspension damping" causality="parameter" variability="fixed" initial="exact" unit="N.s/m" start="7.5"/>
    <Float64 name="Bus" valueReference="7" description="Design model: tyre damping" causality="parameter" variability="fixed" initial="exact" unit="N.s/m" start="5"/>
    <Float64 name="actuator_gain" valueReference="8" description="Design model: actuator force per unit of commanded Fc (scales the Fc column of B; 0 = no actuator authority, uncontrollable)" causality="parameter" variability="fixed" initial="exact" unit="1" start="1"/>
    <Float64 name="K1_manual" valueReference="9" description="ManualGain: feedback gain on the suspension travel x1 (Fc = -(K1 x1 + K2 x2 + K3 x3 + K4 x4))" causality="parameter" variability="fixed" initial="exact" unit="N/m" start="5.5"/>
    <Float64 name="K2_manual" valueReference="10" description="ManualGain: feedback gain on the body velocity x2 (Fc = -(K1 x1 + K2 x2 + K3 x3 + K4 x4))" causality="parameter" variability="fixed" initial="exact" unit="N.s/m" start="93"/>
    <Float64 name="K3_manual" valueReference="11" description="ManualGain: feedback gain on the tyre deflection x3 (Fc = -(K1 x1 + K2 x2 + K3 x3 + K4 x4))" causality="parameter" variability="fixed" initial="exact" unit="N/m" start="-44"/>
    <Float64 name="K4_manual" valueReference="12" description="ManualGain: feedback gain on the tyre velocity x4 (Fc = -(K1 x1 + K2 x2 + K3 x3 + K4 x4))" causality="parameter" variability="fixed" initial="exact" unit="N.s/m" start="3.7"/>
    <Float64 name="p1_re" valueReference="13" description="PolePlacement: real part of the desired closed-loop pole p1" causality="parameter" variability="fixed" initial="exact" unit="rad/s" start="-10"/>
    <Float64 name="p1_im" valueReference="14" description="PolePlacement: imaginary part of the desired closed-loop pole p1 (complex poles in conjugate pairs)" causality="parameter" variability="fixed" initial="exact" unit="rad/s" start="55"/>
    <Float64 name="p2_re" valueReference="15" description="PolePlacement: real part of the desired closed-loop pole p2" causality="parameter" variability="fixed" initial="exact" unit="rad/s" start="-10"/>
    <Float64 name="p2_im" valueReference="16" description="PolePlacement: imaginary part of the desired closed-loop pole p2 (complex poles in conjugate pairs)" causality="parameter" variability="fixed" initial="exact" unit="rad/s" start="-55"/>
    <Float64 name="p3_re" valueReference="17" description="PolePlacement: real part of the desired closed-loop pole p3" causality="parameter" variability="fixed" initial="exact" unit="rad/s" start="-15"/>
    <Float64 name="p3_im" valueReference="18" description="PolePlacement: imaginary part of the desired closed-loop pole p3 (complex poles in conjugate pairs)" causality="parameter" variability="fixed" initial="exact" unit="rad/s" start="15"/>
    <Float64 name="p4_re" valueReference="19" description="PolePlacement: real part of the desired closed-loop pole p4" causality="parameter" variability="fixed" initial="exact" unit="rad/s" start="-15"/>
    <Float64 name="p4_im" valueReference="20" description="PolePlacement: imaginary part of the desired closed-loop pole p4 (complex poles in conjugate pairs)" causality="parameter" variability="fixed" initial="exact" unit="rad/s" start="-15"/>
    <Float64 name="q1" valueReference="21" description="LQR: state weight q1 = Q(1,1) on the suspension travel x1 (Q = diag(q1..q4), &gt;= 0)" causality="parameter" variability="fixed" initial="exact" start="100"/>
    <Float64 name="q2" valueReference="22" description="LQR: state weight q2 = Q(2,2) on the body velocity x2 (Q = diag(q1..q4), &gt;= 0)" causality="parameter" variability="fixed" initial="exact" start="100"/>
    <Float64 name="q3" valueReference="23" description="LQR: state weight q3 = Q(3,3) on the tyre deflection x3 (Q = diag(q1..q4), &gt;= 0)" causality="parameter" variability="fixed" initial="exact" start="100"/>
    <Float64 name="q4" valueReference="24" description="LQR: state weight q4 = Q(4,4) on the tyre velocity x4 (Q = diag(q1..q4), &gt;= 0)" causality="parameter" variability="fixed" initial="exact" start="1"/>
    <Float64 name="R" valueReference="25" description="LQR: control weight R on Fc^2 (&gt; 0)" causality="parameter" variability="fixed" initial="exact" start="0.01"/>
    <Float64 name="Fc_max" valueReference="26" description="Actuator force limit: |Fc| &lt;= Fc_max (0 = no limit); the poles are those of the unlimited design" causality="parameter" variability="fixed" initial="exact" unit="N" start="0"/>
    <Float64 name="x1" valueReference="27" description="Measured state: suspension travel x1" causality="input" variability="continuous" unit="m" start="0"/>
    <Float64 name="x2" valueReference="28" description="Measured state: body velocity x2" causality="input" variability="continuous" unit="m/s" start="0"/>
    <Float64 name="x3" valueReference="29" description="Measured state: tyre deflection x3" causality="input" variability="continuous" unit="m" start="0"/>
    <Float64 name="x4" valueReference="30" description="Measured state: tyre velocity x4" causality="input" variability="continuous" unit="m/s" start="0"/>
    <Float64 name="Fc" valueReference="31" description="Actuator force command Fc = -(K1 x1 + K2 x2 + K3 x3 + K4 x4), limited to +-Fc_max; positive pushes body and tyre apart" causality="output" variability="continuous" initial="calculated" unit="N"/>
    <Float64 name="K1" valueReference="32" description="Feedback gain in use on the suspension travel x1: designed (PolePlacement, LQR), K1_manual (ManualGain) or 0 (Off)" causality="calculatedParameter" variability="fixed" initial="calculated" unit="N/m"/>
    <Float64 name="K2" valueReference="33" description="Feedback gain in use on the body velocity x2: designed (PolePlacement, LQR), K2_manual (ManualGain) or 0 (Off)" causality="calculatedParameter" variability="fixed" initial="calculated" unit="N.s/m"/>
    <Float64 name="K3" valueReference="34" description="Feedback gain in use on the tyre deflection x3: designed (PolePlacement, LQR), K3_manual (ManualGain) or 0 (Off)" causality="calculatedParameter" variability="fixed" initial="calculated" unit="N/m"/>
    <Float64 name="K4" valueReference="35" description="Feedback gain in use on the tyre velocity x4: designed (PolePlacement, LQR), K4_manual (ManualGain) or 0 (Off)" causality="calculatedParameter" variability="fixed" initial="calculated" unit="N.s/m"/>
    <Float64 name="pole1_re" valueReference="36" description="Closed-loop pole 1 of the design model (eigenvalue of A - B K; sorted by real part, then imaginary part, descending): real part" causality="calculatedParameter" variability="fixed" initial="calculated" unit="rad/s"/>
    <Float64 name="pole1_im" valueReference="37" description="Closed-loop pole 1: imaginary part" causality="calculatedParameter" variability="fixed" initial="calculated" unit="rad/s"/>
    <Float64 name="pole2_re" valueReference="38" description="Closed-loop pole 2 of the design model (eigenvalue of A - B K; sorted by real part, then imaginary part, descending): real part" causality="calculatedParameter" variability="fixed" initial="calculated" unit="rad/s"/>
    <Float64 name="pole2_im" valueReference="39" description="Closed-loop pole 2: imaginary part" causality="calculatedParameter" variability="fixed" initial="calculated" unit="rad/s"/>
    <Float64 name="pole3_re" valueReference="40" description="Closed-loop pole 3 of the design model (eigenvalue of A - B K; sorted by real part, then imaginary part, descending): real part" causality="calculatedParameter" variability="fixed" initial="calculated" unit="rad/s"/>
    <Float64 name="pole3_im" valueReference="41" description="Closed-loop pole 3: imaginary part" causality="calculatedParameter" variability="fixed" initial="calculated" unit="rad/s"/>
    <Float64 name="pole4_re" valueReference="42" description="Closed-loop pole 4 of the design model (eigenvalue of A - B K; sorted by real part, then imaginary part, descending): real part" causality="calculatedParameter" variability="fixed" initial="calculated" unit="rad/s"/>
    <Float64 name="pole4_im" valueReference="43" description="Closed-loop pole 4: imaginary part" causality="calculatedParameter" variability="fixed" initial="calculated" unit="rad/s"/>
  </ModelVariables>
  <ModelStructure>
    <Output valueReference="31" dependencies="27 28 29 30"/>
    <InitialUnknown valueReference="31"/>
    <InitialUnknown valueReference="32"/>
    <InitialUnknown valueReference="33"/>
    <InitialUnknown valueReference="34"/>
    <InitialUnknown valueReference="35"/>
    <InitialUnknown valueReference="36"/>
    <InitialUnknown valueReference="37"/>
    <InitialUnknown valueReference="38"/>
    <InitialUnknown valueReference="39"/>
    <InitialUnknown valueReference="40"/>
    <InitialUnknown valueReference="41"/>
    <InitialUnknown valueReference="42"/>
    <InitialUnknown valueReference="43"/>
  </ModelStructure>
</fmiModelDescription>
