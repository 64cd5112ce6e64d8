<?xml version="1.0" encoding="UTF-8"?>
<fmiModelDescription fmiVersion="3.0" modelName="Types3" instantiationToken="{types3-0001}"
    generationTool="vdcosim tests" description="every FMI 3.0 type">
  <CoSimulation modelIdentifier="Types3" canHandleVariableCommunicationStepSize="true"/>
  <UnitDefinitions><Unit name="m"><BaseUnit m="1"/><DisplayUnit name="mm" factor="0.001"/></Unit></UnitDefinitions>
  
  <DefaultExperiment startTime="0" stopTime="1" stepSize="0.1"/>
  <ModelVariables>
    <Float64 name="time" valueReference="0" causality="independent" variability="continuous"/>
    <Int8 name="Int8_in" valueReference="10" causality="input" start="0"/>
    <Int8 name="Int8_out" valueReference="11" causality="output"/>
    <Int8 name="Int8_min" valueReference="12" causality="output"/>
    <Int8 name="Int8_max" valueReference="13" causality="output"/>
    <UInt8 name="UInt8_in" valueReference="14" causality="input" start="0"/>
    <UInt8 name="UInt8_out" valueReference="15" causality="output"/>
    <UInt8 name="UInt8_min" valueReference="16" causality="output"/>
    <UInt8 name="UInt8_max" valueReference="17" causality="output"/>
    <Int16 name="Int16_in" valueReference="18" causality="input" start="0"/>
    <Int16 name="Int16_out" valueReference="19" causality="output"/>
    <Int16 name="Int16_min" valueReference="20" causality="output"/>
    <Int16 name="Int16_max" valueReference="21" causality="output"/>
    <UInt16 name="UInt16_in" valueReference="22" causality="input" start="0"/>
    <UInt16 name="UInt16_out" valueReference="23" causality="output"/>
    <UInt16 name="UInt16_min" valueReference="24" causality="output"/>
    <UInt16 name="UInt16_max" valueReference="25" causality="output"/>
    <Int32 name="Int32_in" valueReference="26" causality="input" start="0"/>
    <Int32 name="Int32_out" valueReference="27" causality="output"/>
    <Int32 name="Int32_min" valueReference="28" causality="output"/>
    <Int32 name="Int32_max" valueReference="29" causality="output"/>
    <UInt32 name="UInt32_in" valueReference="30" causality="input" start="0"/>
    <UInt32 name="UInt32_out" valueReference="31" causality="output"/>
    <UInt32 name="UInt32_min" valueReference="32" causality="output"/>
    <UInt32 name="UInt32_max" valueReference="33" causality="output"/>
    <Int64 name="Int64_in" valueReference="34" causality="input" start="0"/>
    <Int64 name="Int64_out" valueReference="35" causality="output"/>
    <Int64 name="Int64_min" valueReference="36" causality="output"/>
    <Int64 name="Int64_max" valueReference="37" causality="output"/>
    <UInt64 name="UInt64_in" valueReference="38" causality="input" start="0"/>
    <UInt64 name="UInt64_out" valueReference="39" causality="output"/>
    <UInt64 name="UInt64_min" valueReference="40" causality="output"/>
    <UInt64 name="UInt64_max" valueReference="41" causality="output"/>
    <Float32 name="f32_in" valueReference="50" causality="input" start="0.1"/>
    <Float32 name="f32_out" valueReference="51" causality="output"/>
    <Float32 name="f32_third" valueReference="52" causality="output"/>
    <Float64 name="u" valueReference="60" causality="input" start="0" unit="m"/>
    <Float64 name="k" valueReference="61" causality="parameter" variability="fixed" start="2"/>
    <Float64 name="y" valueReference="62" causality="output" unit="m"/>
    <Float64 name="t_end" valueReference="63" causality="parameter" variability="fixed" start="1e300"/>
    <Boolean name="b_in" valueReference="70" causality="input" start="false"/>
    <Boolean name="b_out" valueReference="71" causality="output"/>
    <String name="s_in" valueReference="80" causality="input"><Start value="abc"/></String>
    <String name="s_out" valueReference="81" causality="output"/>
    <Binary name="bin_in" valueReference="90" causality="input"><Start value="00ff10"/></Binary>
    <Binary name="bin_out" valueReference="91" causality="output"/>
    <Float64 name="arr" valueReference="100" causality="output"><Dimension start="3"/></Float64>
    <UInt64 name="n" valueReference="110" causality="structuralParameter" variability="fixed" start="2"/>
    <Float64 name="v" valueReference="111" causality="output" variability="discrete" initial="exact" start="10 20"><Dimension valueReference="110"/></Float64>
  </ModelVariables>
  <ModelStructure>
    <Output valueReference="11"/>
    <Output valueReference="12"/>
    <Output valueReference="13"/>
    <Output valueReference="15"/>
    <Output valueReference="16"/>
    <Output valueReference="17"/>
    <Output valueReference="19"/>
    <Output valueReference="20"/>
    <Output valueReference="21"/>
    <Output valueReference="23"/>
    <Output valueReference="24"/>
    <Output valueReference="25"/>
    <Output valueReference="27"/>
    <Output valueReference="28"/>
    <Output valueReference="29"/>
    <Output valueReference="31"/>
    <Output valueReference="32"/>
    <Output valueReference="33"/>
    <Output valueReference="35"/>
    <Output valueReference="36"/>
    <Output valueReference="37"/>
    <Output valueReference="39"/>
    <Output valueReference="40"/>
    <Output valueReference="41"/>
    <Output valueReference="51"/>
    <Output valueReference="52"/>
    <Output valueReference="62"/>
    <Output valueReference="71"/>
    <Output valueReference="81"/>
    <Output valueReference="91"/>
    <Output valueReference="100"/>
    <Output valueReference="111"/>
  </ModelStructure>
</fmiModelDescription>
