<?xml version="1.0" encoding="UTF-8"?>
<fmiModelDescription fmiVersion="3.0" modelName="OdinPlant" instantiationToken="{5b0d7c2e-8f41-4a9e-b3d6-0d1e2a7f6c45}" description="ODIN AUV (Ismail et al. 2014, appendix) as a rapier3d-f64 rigid body with Fossen&apos;s damping, restoring forces, added mass and 8 thrusters (saturation, lag, health)" author="odin-region" version="0.1.0" generationTool="odin-region fmi-shell 0.1.0" variableNamingConvention="structured">
  <CoSimulation modelIdentifier="OdinPlant3" canGetAndSetFMUState="true" canSerializeFMUState="true" providesDirectionalDerivatives="false" providesAdjointDerivatives="false" providesPerElementDependencies="false" canHandleVariableCommunicationStepSize="true" maxOutputDerivativeOrder="0" providesIntermediateUpdate="false" mightReturnEarlyFromDoStep="false" canReturnEarlyAfterIntermediateUpdate="false" hasEventMode="false" providesEvaluateDiscreteStates="false"/>
  <UnitDefinitions>
    <Unit name="m">
      <BaseUnit m="1"/>
    </Unit>
    <Unit name="m/s">
      <BaseUnit m="1" s="-1"/>
    </Unit>
    <Unit name="rad">
      <BaseUnit rad="1"/>
      <DisplayUnit name="deg" factor="57.29577951308232"/>
    </Unit>
    <Unit name="rad/s">
      <BaseUnit s="-1" rad="1"/>
      <DisplayUnit name="deg/s" factor="57.29577951308232"/>
    </Unit>
    <Unit name="N">
      <BaseUnit kg="1" m="1" s="-2"/>
    </Unit>
    <Unit name="s">
      <BaseUnit s="1"/>
    </Unit>
  </UnitDefinitions>
  <LogCategories>
    <Category name="logEvents" description="Calls of the FMI functions and changes of the state machine"/>
    <Category name="logStatusWarning" description="Messages with status fmi2Warning"/>
    <Category name="logStatusDiscard" description="Messages with status fmi2Discard"/>
    <Category name="logStatusError" description="Messages with status fmi2Error"/>
    <Category name="logStatusFatal" description="Messages with status fmi2Fatal"/>
    <Category name="logAll" description="All messages"/>
  </LogCategories>
  <DefaultExperiment startTime="0.0" stopTime="300.0" stepSize="0.01"/>
  <ModelVariables>
    <Float64 name="time" valueReference="45" description="Simulation time" causality="independent" variability="continuous" unit="s"/>
    <Float64 name="F_th" valueReference="0" description="[1] commanded force of thruster 1 (E column 1), held over a step; [2] commanded force of thruster 2 (E column 2), held over a step; [3] commanded force of thruster 3 (E column 3), held over a step; [4] commanded force of thruster 4 (E column 4), held over a step; [5] commanded force of thruster 5 (E column 5), held over a step; [6] commanded force of thruster 6 (E column 6), held over a step; [7] commanded force of thruster 7 (E column 7), held over a step; [8] commanded force of thruster 8 (E column 8), held over a step" causality="input" variability="continuous" unit="N" start="0.0 0.0 0.0 0.0 0.0 0.0 0.0 0.0">
      <Dimension start="8"/>
    </Float64>
    <Float64 name="thruster_health" valueReference="8" description="[1] health of thruster 1: 1 healthy, 0 failed, between them the delivered fraction; [2] health of thruster 2: 1 healthy, 0 failed, between them the delivered fraction; [3] health of thruster 3: 1 healthy, 0 failed, between them the delivered fraction; [4] health of thruster 4: 1 healthy, 0 failed, between them the delivered fraction; [5] health of thruster 5: 1 healthy, 0 failed, between them the delivered fraction; [6] health of thruster 6: 1 healthy, 0 failed, between them the delivered fraction; [7] health of thruster 7: 1 healthy, 0 failed, between them the delivered fraction; [8] health of thruster 8: 1 healthy, 0 failed, between them the delivered fraction" causality="input" variability="continuous" start="1.0 1.0 1.0 1.0 1.0 1.0 1.0 1.0" min="0.0" max="1.0">
      <Dimension start="8"/>
    </Float64>
    <Float64 name="current" valueReference="16" description="[1] ocean current, earth frame (north); [2] ocean current, earth frame (east); [3] ocean current, earth frame (down)" causality="input" variability="continuous" unit="m/s" start="0.0 0.0 0.0">
      <Dimension start="3"/>
    </Float64>
    <Float64 name="eta" valueReference="19" description="[1] pose, NED, ZYX Euler: x (north) (angles continued without jumps: phi, psi unwrapped past +-pi, theta goes on past +-pi/2 where the vehicle pitches over); [2] pose, NED, ZYX Euler: y (east) (angles continued without jumps: phi, psi unwrapped past +-pi, theta goes on past +-pi/2 where the vehicle pitches over); [3] pose, NED, ZYX Euler: z (down) (angles continued without jumps: phi, psi unwrapped past +-pi, theta goes on past +-pi/2 where the vehicle pitches over); [4] pose, NED, ZYX Euler: roll phi (angles continued without jumps: phi, psi unwrapped past +-pi, theta goes on past +-pi/2 where the vehicle pitches over); [5] pose, NED, ZYX Euler: pitch theta (angles continued without jumps: phi, psi unwrapped past +-pi, theta goes on past +-pi/2 where the vehicle pitches over); [6] pose, NED, ZYX Euler: yaw psi (angles continued without jumps: phi, psi unwrapped past +-pi, theta goes on past +-pi/2 where the vehicle pitches over) [element units: m, m, m, rad, rad, rad]" causality="output" variability="continuous" initial="calculated">
      <Dimension start="6"/>
    </Float64>
    <Float64 name="nu" valueReference="25" description="[1] body-frame velocity of the body origin: surge u; [2] body-frame velocity of the body origin: sway v; [3] body-frame velocity of the body origin: heave w; [4] body-frame velocity of the body origin: roll rate p; [5] body-frame velocity of the body origin: pitch rate q; [6] body-frame velocity of the body origin: yaw rate r [element units: m/s, m/s, m/s, rad/s, rad/s, rad/s]" causality="output" variability="continuous" initial="calculated">
      <Dimension start="6"/>
    </Float64>
    <Float64 name="eta_start" valueReference="31" description="[1] initial pose: x (north); [2] initial pose: y (east); [3] initial pose: z (down); [4] initial pose: roll phi; [5] initial pose: pitch theta; [6] initial pose: yaw psi [element units: m, m, m, rad, rad, rad]" causality="parameter" variability="fixed" initial="exact" start="1.5 0.0 -1.2 0.0 0.0 0.0">
      <Dimension start="6"/>
    </Float64>
    <Float64 name="nu_start" valueReference="37" description="[1] initial velocity: surge u; [2] initial velocity: sway v; [3] initial velocity: heave w; [4] initial velocity: roll rate p; [5] initial velocity: pitch rate q; [6] initial velocity: yaw rate r [element units: m/s, m/s, m/s, rad/s, rad/s, rad/s]" causality="parameter" variability="fixed" initial="exact" start="0.0 0.0 0.0 0.0 0.0 0.0">
      <Dimension start="6"/>
    </Float64>
    <Float64 name="F_max" valueReference="43" description="saturation of every thruster, |F| &lt;= F_max (&gt; 0)" causality="parameter" variability="fixed" initial="exact" unit="N" start="100.0" min="0.0"/>
    <Float64 name="thruster_time_constant" valueReference="44" description="first-order lag of the thrusters; 0 = none" causality="parameter" variability="fixed" initial="exact" unit="s" start="0.0" min="0.0"/>
  </ModelVariables>
  <ModelStructure>
    <Output valueReference="19" dependencies=""/>
    <Output valueReference="25" dependencies=""/>
    <InitialUnknown valueReference="19"/>
    <InitialUnknown valueReference="25"/>
  </ModelStructure>
</fmiModelDescription>
