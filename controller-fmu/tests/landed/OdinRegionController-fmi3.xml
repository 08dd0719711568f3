<?xml version="1.0" encoding="UTF-8"?>
<fmiModelDescription fmiVersion="3.0" modelName="OdinRegionController" instantiationToken="{5f1c2a9e-7d43-4b8e-9a61-0d2e4c6b8a10}" description="Adaptive region tracking control with fault-tolerant thrust allocation for the ODIN AUV (Ismail, Faudzi, Dunnigan 2014), NED / SNAME conventions" author="odin-region" version="0.1.0" generationTool="odin-region fmi-shell 0.1.0" variableNamingConvention="structured">
  <CoSimulation modelIdentifier="OdinRegionController3" canGetAndSetFMUState="true" canSerializeFMUState="true" providesDirectionalDerivatives="false" providesAdjointDerivatives="false" providesPerElementDependencies="false" canHandleVariableCommunicationStepSize="true" maxOutputDerivativeOrder="0" providesIntermediateUpdate="false" mightReturnEarlyFromDoStep="false" canReturnEarlyAfterIntermediateUpdate="false" hasEventMode="false" providesEvaluateDiscreteStates="false"/>
  <UnitDefinitions>
    <Unit name="m">
      <BaseUnit m="1"/>
    </Unit>
    <Unit name="rad">
      <BaseUnit rad="1"/>
    </Unit>
    <Unit name="m/s">
      <BaseUnit m="1" s="-1"/>
    </Unit>
    <Unit name="rad/s">
      <BaseUnit s="-1" rad="1"/>
    </Unit>
    <Unit name="m/s2">
      <BaseUnit m="1" s="-2"/>
    </Unit>
    <Unit name="rad/s2">
      <BaseUnit s="-2" rad="1"/>
    </Unit>
    <Unit name="s-1">
      <BaseUnit s="-1"/>
    </Unit>
    <Unit name="s-2">
      <BaseUnit s="-2"/>
    </Unit>
    <Unit name="N">
      <BaseUnit kg="1" m="1" s="-2"/>
    </Unit>
    <Unit name="N.m">
      <BaseUnit kg="1" m="2" s="-2"/>
    </Unit>
    <Unit name="N.s/m">
      <BaseUnit kg="1" s="-1"/>
    </Unit>
    <Unit name="N.m.s/rad">
      <BaseUnit kg="1" m="2" s="-1" rad="-1"/>
    </Unit>
    <Unit name="kg">
      <BaseUnit kg="1"/>
    </Unit>
    <Unit name="kg.m">
      <BaseUnit kg="1" m="1"/>
    </Unit>
    <Unit name="kg.m2">
      <BaseUnit kg="1" m="2"/>
    </Unit>
    <Unit name="kg/m">
      <BaseUnit kg="1" m="-1"/>
    </Unit>
    <Unit name="kg.m2/s">
      <BaseUnit kg="1" m="2" s="-1"/>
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
    <Float64 name="time" valueReference="144" description="Simulation time" causality="independent" variability="continuous" unit="s"/>
    <Float64 name="eta" valueReference="0" description="Measured pose [x, y, z, phi, theta, psi] in NED, ZYX Euler angles [element units: m, m, m, rad, rad, rad]" causality="input" variability="continuous" start="0.0 0.0 0.0 0.0 0.0 0.0">
      <Dimension start="6"/>
    </Float64>
    <Float64 name="nu" valueReference="6" description="Measured body velocity [u, v, w, p, q, r] [element units: m/s, m/s, m/s, rad/s, rad/s, rad/s]" causality="input" variability="continuous" start="0.0 0.0 0.0 0.0 0.0 0.0">
      <Dimension start="6"/>
    </Float64>
    <Float64 name="eta_d" valueReference="12" description="Reference point of the region (used when reference = 0) [element units: m, m, m, rad, rad, rad]" causality="input" variability="continuous" start="0.0 0.0 0.0 0.0 0.0 0.0">
      <Dimension start="6"/>
    </Float64>
    <Float64 name="eta_d_dot" valueReference="18" description="Time derivative of eta_d (earth frame rates) [element units: m/s, m/s, m/s, rad/s, rad/s, rad/s]" causality="input" variability="continuous" start="0.0 0.0 0.0 0.0 0.0 0.0">
      <Dimension start="6"/>
    </Float64>
    <Float64 name="eta_d_ddot" valueReference="24" description="Second time derivative of eta_d [element units: m/s2, m/s2, m/s2, rad/s2, rad/s2, rad/s2]" causality="input" variability="continuous" start="0.0 0.0 0.0 0.0 0.0 0.0">
      <Dimension start="6"/>
    </Float64>
    <Float64 name="region_scale" valueReference="30" description="Diagonal of the region scaling B(t), each &gt; 0" causality="input" variability="continuous" start="1.0 1.0 1.0 1.0 1.0 1.0">
      <Dimension start="6"/>
    </Float64>
    <Float64 name="region_scale_dot" valueReference="36" description="Time derivative of region_scale" causality="input" variability="continuous" unit="s-1" start="0.0 0.0 0.0 0.0 0.0 0.0">
      <Dimension start="6"/>
    </Float64>
    <Float64 name="region_scale_ddot" valueReference="42" description="Second time derivative of region_scale" causality="input" variability="continuous" unit="s-2" start="0.0 0.0 0.0 0.0 0.0 0.0">
      <Dimension start="6"/>
    </Float64>
    <Float64 name="thruster_health" valueReference="48" description="Thruster efficiency in [0, 1]: 1 healthy, 0 failed (gets exactly 0 N)" causality="input" variability="continuous" start="1.0 1.0 1.0 1.0 1.0 1.0 1.0 1.0">
      <Dimension start="8"/>
    </Float64>
    <Float64 name="kappa_r" valueReference="56" description="Region half-size kappa_r of f = sum s_i (eta_i - eta_d,i)^2 - kappa_r^2 (0.001 = conventional tracking)" causality="parameter" variability="fixed" initial="exact" start="0.25"/>
    <Float64 name="k_p" valueReference="57" description="Gain k_p of the region potential P = k_p/2 max(0, f)^2" causality="parameter" variability="fixed" initial="exact" start="28.0"/>
    <Float64 name="alpha" valueReference="58" description="Gain alpha of the region error in nu_r and tau" causality="parameter" variability="fixed" initial="exact" start="1.0"/>
    <Float64 name="K_v" valueReference="59" description="Diagonal of the velocity gain K_v [element units: N.s/m, N.s/m, N.s/m, N.m.s/rad, N.m.s/rad, N.m.s/rad]" causality="parameter" variability="fixed" initial="exact" start="1.08 1.08 1.08 1.1 1.1 1.1">
      <Dimension start="6"/>
    </Float64>
    <Float64 name="L_d" valueReference="65" description="Diagonal of the adaptation gain L_d (units of theta^2 per unit of Y^T r)" causality="parameter" variability="fixed" initial="exact" start="25371.71307942351 28.22265625 15.481271166776597 44436.63999999999 56644.0 38220.25 3.1176463100185776 2716.038369140625">
      <Dimension start="8"/>
    </Float64>
    <Float64 name="theta_hat_start" valueReference="73" description="Initial estimate of theta = [m+X_udot, m z_G, I, |d_t1|, |d_r1|, |d_r2|, W-B, z_G W] [element units: kg, kg.m, kg.m2, kg/m, kg.m2, kg.m2/s, N, N.m]" causality="parameter" variability="fixed" initial="exact" start="159.28500582108634 5.3125 3.9346246538617375 210.79999999999998 238.0 195.5 1.7656857902861929 52.115625">
      <Dimension start="8"/>
    </Float64>
    <Float64 name="F_max" valueReference="81" description="Thruster limit |F_i| &lt;= F_max used by allocators 1-3 (the pseudoinverse, allocator 0, ignores it); the plant&apos;s default is the same 100 N" causality="parameter" variability="fixed" initial="exact" unit="N" start="100.0"/>
    <Float64 name="F_th" valueReference="82" description="Commanded thruster forces (thrusters 1-4 horizontal, 5-8 vertical)" causality="output" variability="continuous" initial="calculated" unit="N">
      <Dimension start="8"/>
    </Float64>
    <Float64 name="tau" valueReference="90" description="Generalized force demanded by the control law (21) [element units: N, N, N, N.m, N.m, N.m]" causality="output" variability="continuous" initial="calculated">
      <Dimension start="6"/>
    </Float64>
    <Float64 name="tau_alloc" valueReference="96" description="Generalized force the allocation delivers, E diag(health) F_th [element units: N, N, N, N.m, N.m, N.m]" causality="output" variability="continuous" initial="calculated">
      <Dimension start="6"/>
    </Float64>
    <Float64 name="region_f" valueReference="102" description="Region function f (&lt;= 0 inside the region)" causality="output" variability="continuous" initial="calculated"/>
    <Float64 name="theta_hat" valueReference="103" description="Current parameter estimate theta_hat [element units: kg, kg.m, kg.m2, kg/m, kg.m2, kg.m2/s, N, N.m]" causality="output" variability="continuous" initial="calculated">
      <Dimension start="8"/>
    </Float64>
    <Float64 name="allocation_wrench_error" valueReference="111" description="Euclidean norm of tau_alloc - tau (N and N.m mixed): 0 when the allocation is exact" causality="output" variability="continuous" initial="calculated" unit="N"/>
    <Int32 name="reference" valueReference="112" description="Source of the reference: 0 = the eta_d inputs, 1 = the scenario path built in" causality="parameter" variability="fixed" initial="exact" start="0" min="0" max="1"/>
    <Int32 name="allocator" valueReference="113" description="Thrust allocation: 0 = weighted pseudoinverse (paper eq. 20), 1 = saturation-weighted (Remark 4), 2 = l-infinity minimax (Remark 2), 3 = box-constrained least squares |F_i| &lt;= F_max (docs/allocation.md)" causality="parameter" variability="fixed" initial="exact" start="0" min="0" max="3"/>
    <Int32 name="allocation_status" valueReference="114" description="0 ok, 1 a thruster command at or beyond F_max (allocators 1-3), 2 healthy thrusters do not span 6 DOF (least squares), 3 no healthy thruster" causality="output" variability="discrete" initial="calculated"/>
    <Boolean name="inside_region" valueReference="115" description="True when region_f &lt;= 0" causality="output" variability="discrete" initial="calculated"/>
    <Int32 name="law" valueReference="116" description="Control law: 0 = the paper&apos;s law (21)-(22); 1 = the robust region law (feed-forward faded inside the region, bounded region error, projected estimates, adaptation conditionally integrated while tau is not delivered, commands within F_max, estimated steady disturbance; docs/controller.md)" causality="parameter" variability="fixed" initial="exact" start="0" min="0" max="1"/>
    <Float64 name="fade_band" valueReference="117" description="Law 1: the path feed-forward fades from full at the region boundary (f = 0) to none at f = -fade_band (units of f: m2 for positions); &gt; 0" causality="parameter" variability="fixed" initial="exact" start="0.02" min="0.0"/>
    <Float64 name="region_error_max" valueReference="118" description="Law 1: bound of the region error |e_B| (the velocity the region term may demand, for region_scale = 1)" causality="parameter" variability="fixed" initial="exact" unit="m/s" start="0.2" min="0.0"/>
    <Float64 name="theta_min" valueReference="119" description="Law 1: lower bounds of theta_hat (projection) [element units: kg, kg.m, kg.m2, kg/m, kg.m2, kg.m2/s, N, N.m]" causality="parameter" variability="fixed" initial="exact" start="93.69706224769784 3.125 2.3144850905069045 124.0 140.0 115.0 1.0386387001683488 30.65625">
      <Dimension start="8"/>
    </Float64>
    <Float64 name="theta_max" valueReference="127" description="Law 1: upper bounds of theta_hat (projection) [element units: kg, kg.m, kg.m2, kg/m, kg.m2, kg.m2/s, N, N.m]" causality="parameter" variability="fixed" initial="exact" start="281.09118674309354 9.375 6.943455271520714 372.0 420.0 345.0 3.1159161005050464 91.96875">
      <Dimension start="8"/>
    </Float64>
    <Float64 name="disturbance_gain" valueReference="135" description="Law 1: adaptation gain of the earth-frame disturbance estimate (north, east, down; N^2/(m/s)/s)" causality="parameter" variability="fixed" initial="exact" start="300.0 300.0 300.0" min="0.0">
      <Dimension start="3"/>
    </Float64>
    <Float64 name="disturbance_max" valueReference="138" description="Law 1: bound of each component of the disturbance estimate" causality="parameter" variability="fixed" initial="exact" unit="N" start="60.0" min="0.0"/>
    <Float64 name="disturbance_band" valueReference="139" description="Law 1: the disturbance estimate adapts where f &gt;= -disturbance_band kappa_r^2 (0: outside the region only, 1: everywhere), in [0, 1]" causality="parameter" variability="fixed" initial="exact" start="1.0" min="0.0" max="1.0"/>
    <Float64 name="disturbance_hat" valueReference="140" description="Law 1: estimated steady disturbance force in the earth frame (north, east, down), compensated in tau; 0 with law 0" causality="output" variability="continuous" initial="calculated" unit="N">
      <Dimension start="3"/>
    </Float64>
    <Float64 name="region_margin" valueReference="143" description="Law 1: the law&apos;s boundary lies this fraction of kappa_r inside the region (kappa_law = kappa_r (1 - region_margin)), so that the vehicle, which rides the law&apos;s boundary, stays inside the region; in [0, 0.5]" causality="parameter" variability="fixed" initial="exact" start="0.02" min="0.0" max="0.5"/>
  </ModelVariables>
  <ModelStructure>
    <Output valueReference="82" dependencies="0 6 12 18 24 30 36 42 48"/>
    <Output valueReference="90" dependencies="0 6 12 18 24 30 36 42 48"/>
    <Output valueReference="96" dependencies="0 6 12 18 24 30 36 42 48"/>
    <Output valueReference="102" dependencies="0 6 12 18 24 30 36 42 48"/>
    <Output valueReference="103" dependencies="0 6 12 18 24 30 36 42 48"/>
    <Output valueReference="111" dependencies="0 6 12 18 24 30 36 42 48"/>
    <Output valueReference="114" dependencies="0 6 12 18 24 30 36 42 48"/>
    <Output valueReference="115" dependencies="0 6 12 18 24 30 36 42 48"/>
    <Output valueReference="140" dependencies="0 6 12 18 24 30 36 42 48"/>
    <InitialUnknown valueReference="82"/>
    <InitialUnknown valueReference="90"/>
    <InitialUnknown valueReference="96"/>
    <InitialUnknown valueReference="102"/>
    <InitialUnknown valueReference="103"/>
    <InitialUnknown valueReference="111"/>
    <InitialUnknown valueReference="114"/>
    <InitialUnknown valueReference="115"/>
    <InitialUnknown valueReference="140"/>
  </ModelStructure>
</fmiModelDescription>
