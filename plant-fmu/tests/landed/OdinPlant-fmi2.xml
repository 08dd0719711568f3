<?xml version="1.0" encoding="UTF-8"?>
<fmiModelDescription fmiVersion="2.0" modelName="OdinPlant" guid="{5b0d7c2e-8f41-4a9e-b3d6-0d1e2a7f6c45}" description="ODIN AUV (Ismail et al. 2014, appendix) as a rapier3d-f64 rigid body with Fossen&apos;s damping, restoring forces, added mass and 8 thrusters (saturation, lag, health)" author="odin-region" version="0.1.0" generationTool="fmi-shell" variableNamingConvention="structured" numberOfEventIndicators="0">
  <CoSimulation modelIdentifier="OdinPlant" canHandleVariableCommunicationStepSize="true" canGetAndSetFMUstate="true" canSerializeFMUstate="true" canNotUseMemoryManagementFunctions="true" providesDirectionalDerivative="false"/>
  <UnitDefinitions>
    <Unit name="m">
      <BaseUnit m="1"/>
    </Unit>
    <Unit name="m/s">
      <BaseUnit m="1" s="-1"/>
    </Unit>
    <Unit name="rad">
      <BaseUnit rad="1"/>
    </Unit>
    <Unit name="rad/s">
      <BaseUnit s="-1" rad="1"/>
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
    <ScalarVariable name="F_th[1]" valueReference="0" description="commanded force of thruster 1 (E column 1), held over a step" causality="input" variability="continuous">
      <Real unit="N" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="F_th[2]" valueReference="1" description="commanded force of thruster 2 (E column 2), held over a step" causality="input" variability="continuous">
      <Real unit="N" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="F_th[3]" valueReference="2" description="commanded force of thruster 3 (E column 3), held over a step" causality="input" variability="continuous">
      <Real unit="N" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="F_th[4]" valueReference="3" description="commanded force of thruster 4 (E column 4), held over a step" causality="input" variability="continuous">
      <Real unit="N" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="F_th[5]" valueReference="4" description="commanded force of thruster 5 (E column 5), held over a step" causality="input" variability="continuous">
      <Real unit="N" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="F_th[6]" valueReference="5" description="commanded force of thruster 6 (E column 6), held over a step" causality="input" variability="continuous">
      <Real unit="N" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="F_th[7]" valueReference="6" description="commanded force of thruster 7 (E column 7), held over a step" causality="input" variability="continuous">
      <Real unit="N" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="F_th[8]" valueReference="7" description="commanded force of thruster 8 (E column 8), held over a step" causality="input" variability="continuous">
      <Real unit="N" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="thruster_health[1]" valueReference="8" description="health of thruster 1: 1 healthy, 0 failed, between them the delivered fraction" causality="input" variability="continuous">
      <Real start="1.0" min="0.0" max="1.0"/>
    </ScalarVariable>
    <ScalarVariable name="thruster_health[2]" valueReference="9" description="health of thruster 2: 1 healthy, 0 failed, between them the delivered fraction" causality="input" variability="continuous">
      <Real start="1.0" min="0.0" max="1.0"/>
    </ScalarVariable>
    <ScalarVariable name="thruster_health[3]" valueReference="10" description="health of thruster 3: 1 healthy, 0 failed, between them the delivered fraction" causality="input" variability="continuous">
      <Real start="1.0" min="0.0" max="1.0"/>
    </ScalarVariable>
    <ScalarVariable name="thruster_health[4]" valueReference="11" description="health of thruster 4: 1 healthy, 0 failed, between them the delivered fraction" causality="input" variability="continuous">
      <Real start="1.0" min="0.0" max="1.0"/>
    </ScalarVariable>
    <ScalarVariable name="thruster_health[5]" valueReference="12" description="health of thruster 5: 1 healthy, 0 failed, between them the delivered fraction" causality="input" variability="continuous">
      <Real start="1.0" min="0.0" max="1.0"/>
    </ScalarVariable>
    <ScalarVariable name="thruster_health[6]" valueReference="13" description="health of thruster 6: 1 healthy, 0 failed, between them the delivered fraction" causality="input" variability="continuous">
      <Real start="1.0" min="0.0" max="1.0"/>
    </ScalarVariable>
    <ScalarVariable name="thruster_health[7]" valueReference="14" description="health of thruster 7: 1 healthy, 0 failed, between them the delivered fraction" causality="input" variability="continuous">
      <Real start="1.0" min="0.0" max="1.0"/>
    </ScalarVariable>
    <ScalarVariable name="thruster_health[8]" valueReference="15" description="health of thruster 8: 1 healthy, 0 failed, between them the delivered fraction" causality="input" variability="continuous">
      <Real start="1.0" min="0.0" max="1.0"/>
    </ScalarVariable>
    <ScalarVariable name="current[1]" valueReference="16" description="ocean current, earth frame (north)" causality="input" variability="continuous">
      <Real unit="m/s" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="current[2]" valueReference="17" description="ocean current, earth frame (east)" causality="input" variability="continuous">
      <Real unit="m/s" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="current[3]" valueReference="18" description="ocean current, earth frame (down)" causality="input" variability="continuous">
      <Real unit="m/s" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="eta[1]" valueReference="19" description="pose, NED, ZYX Euler: x (north) (angles continued without jumps: phi, psi unwrapped past +-pi, theta goes on past +-pi/2 where the vehicle pitches over)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="eta[2]" valueReference="20" description="pose, NED, ZYX Euler: y (east) (angles continued without jumps: phi, psi unwrapped past +-pi, theta goes on past +-pi/2 where the vehicle pitches over)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="eta[3]" valueReference="21" description="pose, NED, ZYX Euler: z (down) (angles continued without jumps: phi, psi unwrapped past +-pi, theta goes on past +-pi/2 where the vehicle pitches over)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="eta[4]" valueReference="22" description="pose, NED, ZYX Euler: roll phi (angles continued without jumps: phi, psi unwrapped past +-pi, theta goes on past +-pi/2 where the vehicle pitches over)" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad"/>
    </ScalarVariable>
    <ScalarVariable name="eta[5]" valueReference="23" description="pose, NED, ZYX Euler: pitch theta (angles continued without jumps: phi, psi unwrapped past +-pi, theta goes on past +-pi/2 where the vehicle pitches over)" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad"/>
    </ScalarVariable>
    <ScalarVariable name="eta[6]" valueReference="24" description="pose, NED, ZYX Euler: yaw psi (angles continued without jumps: phi, psi unwrapped past +-pi, theta goes on past +-pi/2 where the vehicle pitches over)" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad"/>
    </ScalarVariable>
    <ScalarVariable name="nu[1]" valueReference="25" description="body-frame velocity of the body origin: surge u" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="nu[2]" valueReference="26" description="body-frame velocity of the body origin: sway v" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="nu[3]" valueReference="27" description="body-frame velocity of the body origin: heave w" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="nu[4]" valueReference="28" description="body-frame velocity of the body origin: roll rate p" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s"/>
    </ScalarVariable>
    <ScalarVariable name="nu[5]" valueReference="29" description="body-frame velocity of the body origin: pitch rate q" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s"/>
    </ScalarVariable>
    <ScalarVariable name="nu[6]" valueReference="30" description="body-frame velocity of the body origin: yaw rate r" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s"/>
    </ScalarVariable>
    <ScalarVariable name="eta_start[1]" valueReference="31" description="initial pose: x (north)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" start="1.5"/>
    </ScalarVariable>
    <ScalarVariable name="eta_start[2]" valueReference="32" description="initial pose: y (east)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="eta_start[3]" valueReference="33" description="initial pose: z (down)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" start="-1.2"/>
    </ScalarVariable>
    <ScalarVariable name="eta_start[4]" valueReference="34" description="initial pose: roll phi" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="eta_start[5]" valueReference="35" description="initial pose: pitch theta" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="eta_start[6]" valueReference="36" description="initial pose: yaw psi" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="nu_start[1]" valueReference="37" description="initial velocity: surge u" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m/s" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="nu_start[2]" valueReference="38" description="initial velocity: sway v" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m/s" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="nu_start[3]" valueReference="39" description="initial velocity: heave w" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m/s" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="nu_start[4]" valueReference="40" description="initial velocity: roll rate p" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad/s" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="nu_start[5]" valueReference="41" description="initial velocity: pitch rate q" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad/s" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="nu_start[6]" valueReference="42" description="initial velocity: yaw rate r" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad/s" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="F_max" valueReference="43" description="saturation of every thruster, |F| &lt;= F_max (&gt; 0)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N" start="100.0" min="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="thruster_time_constant" valueReference="44" description="first-order lag of the thrusters; 0 = none" causality="parameter" variability="fixed" initial="exact">
      <Real unit="s" start="0.0" min="0.0"/>
    </ScalarVariable>
  </ModelVariables>
  <ModelStructure>
    <Outputs>
      <Unknown index="20" dependencies=""/>
      <Unknown index="21" dependencies=""/>
      <Unknown index="22" dependencies=""/>
      <Unknown index="23" dependencies=""/>
      <Unknown index="24" dependencies=""/>
      <Unknown index="25" dependencies=""/>
      <Unknown index="26" dependencies=""/>
      <Unknown index="27" dependencies=""/>
      <Unknown index="28" dependencies=""/>
      <Unknown index="29" dependencies=""/>
      <Unknown index="30" dependencies=""/>
      <Unknown index="31" dependencies=""/>
    </Outputs>
    <InitialUnknowns>
      <Unknown index="20"/>
      <Unknown index="21"/>
      <Unknown index="22"/>
      <Unknown index="23"/>
      <Unknown index="24"/>
      <Unknown index="25"/>
      <Unknown index="26"/>
      <Unknown index="27"/>
      <Unknown index="28"/>
      <Unknown index="29"/>
      <Unknown index="30"/>
      <Unknown index="31"/>
    </InitialUnknowns>
  </ModelStructure>
</fmiModelDescription>
