<?xml version="1.0" encoding="UTF-8"?>
<fmiModelDescription fmiVersion="2.0" modelName="OdinRegionController" guid="{5f1c2a9e-7d43-4b8e-9a61-0d2e4c6b8a10}" description="Adaptive region tracking control with fault-tolerant thrust allocation for the ODIN AUV (Ismail, Faudzi, Dunnigan 2014), NED / SNAME conventions" author="odin-region" version="0.1.0" generationTool="odin-region fmi-shell 0.1.0" variableNamingConvention="structured" numberOfEventIndicators="0">
  <CoSimulation modelIdentifier="OdinRegionController" canHandleVariableCommunicationStepSize="true" canGetAndSetFMUstate="true" canSerializeFMUstate="true" canNotUseMemoryManagementFunctions="true" providesDirectionalDerivative="false"/>
  <UnitDefinitions>
    <Unit name="m">
      <BaseUnit m="1"/>
    </Unit>
    <Unit name="rad">
      <BaseUnit rad="1"/>
      <DisplayUnit name="deg" factor="57.29577951308232"/>
    </Unit>
    <Unit name="m/s">
      <BaseUnit m="1" s="-1"/>
    </Unit>
    <Unit name="rad/s">
      <BaseUnit s="-1" rad="1"/>
      <DisplayUnit name="deg/s" factor="57.29577951308232"/>
    </Unit>
    <Unit name="m/s2">
      <BaseUnit m="1" s="-2"/>
    </Unit>
    <Unit name="rad/s2">
      <BaseUnit s="-2" rad="1"/>
      <DisplayUnit name="deg/s2" factor="57.29577951308232"/>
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
    <ScalarVariable name="eta[1]" valueReference="0" description="Measured pose [x, y, z, phi, theta, psi] in NED, ZYX Euler angles" causality="input" variability="continuous">
      <Real unit="m" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="eta[2]" valueReference="1" description="Measured pose [x, y, z, phi, theta, psi] in NED, ZYX Euler angles" causality="input" variability="continuous">
      <Real unit="m" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="eta[3]" valueReference="2" description="Measured pose [x, y, z, phi, theta, psi] in NED, ZYX Euler angles" causality="input" variability="continuous">
      <Real unit="m" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="eta[4]" valueReference="3" description="Measured pose [x, y, z, phi, theta, psi] in NED, ZYX Euler angles" causality="input" variability="continuous">
      <Real unit="rad" displayUnit="deg" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="eta[5]" valueReference="4" description="Measured pose [x, y, z, phi, theta, psi] in NED, ZYX Euler angles" causality="input" variability="continuous">
      <Real unit="rad" displayUnit="deg" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="eta[6]" valueReference="5" description="Measured pose [x, y, z, phi, theta, psi] in NED, ZYX Euler angles" causality="input" variability="continuous">
      <Real unit="rad" displayUnit="deg" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="nu[1]" valueReference="6" description="Measured body velocity [u, v, w, p, q, r]" causality="input" variability="continuous">
      <Real unit="m/s" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="nu[2]" valueReference="7" description="Measured body velocity [u, v, w, p, q, r]" causality="input" variability="continuous">
      <Real unit="m/s" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="nu[3]" valueReference="8" description="Measured body velocity [u, v, w, p, q, r]" causality="input" variability="continuous">
      <Real unit="m/s" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="nu[4]" valueReference="9" description="Measured body velocity [u, v, w, p, q, r]" causality="input" variability="continuous">
      <Real unit="rad/s" displayUnit="deg/s" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="nu[5]" valueReference="10" description="Measured body velocity [u, v, w, p, q, r]" causality="input" variability="continuous">
      <Real unit="rad/s" displayUnit="deg/s" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="nu[6]" valueReference="11" description="Measured body velocity [u, v, w, p, q, r]" causality="input" variability="continuous">
      <Real unit="rad/s" displayUnit="deg/s" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="eta_d[1]" valueReference="12" description="Reference point of the region (used when reference = 0)" causality="input" variability="continuous">
      <Real unit="m" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="eta_d[2]" valueReference="13" description="Reference point of the region (used when reference = 0)" causality="input" variability="continuous">
      <Real unit="m" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="eta_d[3]" valueReference="14" description="Reference point of the region (used when reference = 0)" causality="input" variability="continuous">
      <Real unit="m" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="eta_d[4]" valueReference="15" description="Reference point of the region (used when reference = 0)" causality="input" variability="continuous">
      <Real unit="rad" displayUnit="deg" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="eta_d[5]" valueReference="16" description="Reference point of the region (used when reference = 0)" causality="input" variability="continuous">
      <Real unit="rad" displayUnit="deg" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="eta_d[6]" valueReference="17" description="Reference point of the region (used when reference = 0)" causality="input" variability="continuous">
      <Real unit="rad" displayUnit="deg" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="eta_d_dot[1]" valueReference="18" description="Time derivative of eta_d (earth frame rates)" causality="input" variability="continuous">
      <Real unit="m/s" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="eta_d_dot[2]" valueReference="19" description="Time derivative of eta_d (earth frame rates)" causality="input" variability="continuous">
      <Real unit="m/s" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="eta_d_dot[3]" valueReference="20" description="Time derivative of eta_d (earth frame rates)" causality="input" variability="continuous">
      <Real unit="m/s" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="eta_d_dot[4]" valueReference="21" description="Time derivative of eta_d (earth frame rates)" causality="input" variability="continuous">
      <Real unit="rad/s" displayUnit="deg/s" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="eta_d_dot[5]" valueReference="22" description="Time derivative of eta_d (earth frame rates)" causality="input" variability="continuous">
      <Real unit="rad/s" displayUnit="deg/s" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="eta_d_dot[6]" valueReference="23" description="Time derivative of eta_d (earth frame rates)" causality="input" variability="continuous">
      <Real unit="rad/s" displayUnit="deg/s" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="eta_d_ddot[1]" valueReference="24" description="Second time derivative of eta_d" causality="input" variability="continuous">
      <Real unit="m/s2" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="eta_d_ddot[2]" valueReference="25" description="Second time derivative of eta_d" causality="input" variability="continuous">
      <Real unit="m/s2" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="eta_d_ddot[3]" valueReference="26" description="Second time derivative of eta_d" causality="input" variability="continuous">
      <Real unit="m/s2" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="eta_d_ddot[4]" valueReference="27" description="Second time derivative of eta_d" causality="input" variability="continuous">
      <Real unit="rad/s2" displayUnit="deg/s2" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="eta_d_ddot[5]" valueReference="28" description="Second time derivative of eta_d" causality="input" variability="continuous">
      <Real unit="rad/s2" displayUnit="deg/s2" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="eta_d_ddot[6]" valueReference="29" description="Second time derivative of eta_d" causality="input" variability="continuous">
      <Real unit="rad/s2" displayUnit="deg/s2" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="region_scale[1]" valueReference="30" description="Diagonal of the region scaling B(t), each &gt; 0" causality="input" variability="continuous">
      <Real start="1.0" min="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="region_scale[2]" valueReference="31" description="Diagonal of the region scaling B(t), each &gt; 0" causality="input" variability="continuous">
      <Real start="1.0" min="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="region_scale[3]" valueReference="32" description="Diagonal of the region scaling B(t), each &gt; 0" causality="input" variability="continuous">
      <Real start="1.0" min="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="region_scale[4]" valueReference="33" description="Diagonal of the region scaling B(t), each &gt; 0" causality="input" variability="continuous">
      <Real start="1.0" min="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="region_scale[5]" valueReference="34" description="Diagonal of the region scaling B(t), each &gt; 0" causality="input" variability="continuous">
      <Real start="1.0" min="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="region_scale[6]" valueReference="35" description="Diagonal of the region scaling B(t), each &gt; 0" causality="input" variability="continuous">
      <Real start="1.0" min="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="region_scale_dot[1]" valueReference="36" description="Time derivative of region_scale" causality="input" variability="continuous">
      <Real unit="s-1" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="region_scale_dot[2]" valueReference="37" description="Time derivative of region_scale" causality="input" variability="continuous">
      <Real unit="s-1" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="region_scale_dot[3]" valueReference="38" description="Time derivative of region_scale" causality="input" variability="continuous">
      <Real unit="s-1" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="region_scale_dot[4]" valueReference="39" description="Time derivative of region_scale" causality="input" variability="continuous">
      <Real unit="s-1" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="region_scale_dot[5]" valueReference="40" description="Time derivative of region_scale" causality="input" variability="continuous">
      <Real unit="s-1" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="region_scale_dot[6]" valueReference="41" description="Time derivative of region_scale" causality="input" variability="continuous">
      <Real unit="s-1" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="region_scale_ddot[1]" valueReference="42" description="Second time derivative of region_scale" causality="input" variability="continuous">
      <Real unit="s-2" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="region_scale_ddot[2]" valueReference="43" description="Second time derivative of region_scale" causality="input" variability="continuous">
      <Real unit="s-2" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="region_scale_ddot[3]" valueReference="44" description="Second time derivative of region_scale" causality="input" variability="continuous">
      <Real unit="s-2" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="region_scale_ddot[4]" valueReference="45" description="Second time derivative of region_scale" causality="input" variability="continuous">
      <Real unit="s-2" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="region_scale_ddot[5]" valueReference="46" description="Second time derivative of region_scale" causality="input" variability="continuous">
      <Real unit="s-2" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="region_scale_ddot[6]" valueReference="47" description="Second time derivative of region_scale" causality="input" variability="continuous">
      <Real unit="s-2" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="thruster_health[1]" valueReference="48" description="Thruster efficiency in [0, 1]: 1 healthy, 0 failed (gets exactly 0 N)" causality="input" variability="continuous">
      <Real start="1.0" min="0.0" max="1.0"/>
    </ScalarVariable>
    <ScalarVariable name="thruster_health[2]" valueReference="49" description="Thruster efficiency in [0, 1]: 1 healthy, 0 failed (gets exactly 0 N)" causality="input" variability="continuous">
      <Real start="1.0" min="0.0" max="1.0"/>
    </ScalarVariable>
    <ScalarVariable name="thruster_health[3]" valueReference="50" description="Thruster efficiency in [0, 1]: 1 healthy, 0 failed (gets exactly 0 N)" causality="input" variability="continuous">
      <Real start="1.0" min="0.0" max="1.0"/>
    </ScalarVariable>
    <ScalarVariable name="thruster_health[4]" valueReference="51" description="Thruster efficiency in [0, 1]: 1 healthy, 0 failed (gets exactly 0 N)" causality="input" variability="continuous">
      <Real start="1.0" min="0.0" max="1.0"/>
    </ScalarVariable>
    <ScalarVariable name="thruster_health[5]" valueReference="52" description="Thruster efficiency in [0, 1]: 1 healthy, 0 failed (gets exactly 0 N)" causality="input" variability="continuous">
      <Real start="1.0" min="0.0" max="1.0"/>
    </ScalarVariable>
    <ScalarVariable name="thruster_health[6]" valueReference="53" description="Thruster efficiency in [0, 1]: 1 healthy, 0 failed (gets exactly 0 N)" causality="input" variability="continuous">
      <Real start="1.0" min="0.0" max="1.0"/>
    </ScalarVariable>
    <ScalarVariable name="thruster_health[7]" valueReference="54" description="Thruster efficiency in [0, 1]: 1 healthy, 0 failed (gets exactly 0 N)" causality="input" variability="continuous">
      <Real start="1.0" min="0.0" max="1.0"/>
    </ScalarVariable>
    <ScalarVariable name="thruster_health[8]" valueReference="55" description="Thruster efficiency in [0, 1]: 1 healthy, 0 failed (gets exactly 0 N)" causality="input" variability="continuous">
      <Real start="1.0" min="0.0" max="1.0"/>
    </ScalarVariable>
    <ScalarVariable name="kappa_r" valueReference="56" description="Region half-size kappa_r of f = sum s_i (eta_i - eta_d,i)^2 - kappa_r^2 (0.001 = conventional tracking)" causality="parameter" variability="fixed" initial="exact">
      <Real start="0.25" min="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="k_p" valueReference="57" description="Gain k_p of the region potential P = k_p/2 max(0, f)^2" causality="parameter" variability="fixed" initial="exact">
      <Real start="28.0" min="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="alpha" valueReference="58" description="Gain alpha of the region error in nu_r and tau" causality="parameter" variability="fixed" initial="exact">
      <Real start="1.0" min="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="K_v[1]" valueReference="59" description="Diagonal of the velocity gain K_v" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N.s/m" start="1.08" min="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="K_v[2]" valueReference="60" description="Diagonal of the velocity gain K_v" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N.s/m" start="1.08" min="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="K_v[3]" valueReference="61" description="Diagonal of the velocity gain K_v" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N.s/m" start="1.08" min="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="K_v[4]" valueReference="62" description="Diagonal of the velocity gain K_v" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N.m.s/rad" start="1.1" min="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="K_v[5]" valueReference="63" description="Diagonal of the velocity gain K_v" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N.m.s/rad" start="1.1" min="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="K_v[6]" valueReference="64" description="Diagonal of the velocity gain K_v" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N.m.s/rad" start="1.1" min="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="L_d[1]" valueReference="65" description="Diagonal of the adaptation gain L_d (units of theta^2 per unit of Y^T r)" causality="parameter" variability="fixed" initial="exact">
      <Real start="25371.71307942351" min="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="L_d[2]" valueReference="66" description="Diagonal of the adaptation gain L_d (units of theta^2 per unit of Y^T r)" causality="parameter" variability="fixed" initial="exact">
      <Real start="28.22265625" min="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="L_d[3]" valueReference="67" description="Diagonal of the adaptation gain L_d (units of theta^2 per unit of Y^T r)" causality="parameter" variability="fixed" initial="exact">
      <Real start="15.481271166776597" min="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="L_d[4]" valueReference="68" description="Diagonal of the adaptation gain L_d (units of theta^2 per unit of Y^T r)" causality="parameter" variability="fixed" initial="exact">
      <Real start="44436.63999999999" min="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="L_d[5]" valueReference="69" description="Diagonal of the adaptation gain L_d (units of theta^2 per unit of Y^T r)" causality="parameter" variability="fixed" initial="exact">
      <Real start="56644.0" min="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="L_d[6]" valueReference="70" description="Diagonal of the adaptation gain L_d (units of theta^2 per unit of Y^T r)" causality="parameter" variability="fixed" initial="exact">
      <Real start="38220.25" min="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="L_d[7]" valueReference="71" description="Diagonal of the adaptation gain L_d (units of theta^2 per unit of Y^T r)" causality="parameter" variability="fixed" initial="exact">
      <Real start="3.1176463100185776" min="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="L_d[8]" valueReference="72" description="Diagonal of the adaptation gain L_d (units of theta^2 per unit of Y^T r)" causality="parameter" variability="fixed" initial="exact">
      <Real start="2716.038369140625" min="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="theta_hat_start[1]" valueReference="73" description="Initial estimate of theta = [m+X_udot, m z_G, I, |d_t1|, |d_r1|, |d_r2|, W-B, z_G W]" causality="parameter" variability="fixed" initial="exact">
      <Real unit="kg" start="159.28500582108634"/>
    </ScalarVariable>
    <ScalarVariable name="theta_hat_start[2]" valueReference="74" description="Initial estimate of theta = [m+X_udot, m z_G, I, |d_t1|, |d_r1|, |d_r2|, W-B, z_G W]" causality="parameter" variability="fixed" initial="exact">
      <Real unit="kg.m" start="5.3125"/>
    </ScalarVariable>
    <ScalarVariable name="theta_hat_start[3]" valueReference="75" description="Initial estimate of theta = [m+X_udot, m z_G, I, |d_t1|, |d_r1|, |d_r2|, W-B, z_G W]" causality="parameter" variability="fixed" initial="exact">
      <Real unit="kg.m2" start="3.9346246538617375"/>
    </ScalarVariable>
    <ScalarVariable name="theta_hat_start[4]" valueReference="76" description="Initial estimate of theta = [m+X_udot, m z_G, I, |d_t1|, |d_r1|, |d_r2|, W-B, z_G W]" causality="parameter" variability="fixed" initial="exact">
      <Real unit="kg/m" start="210.79999999999998"/>
    </ScalarVariable>
    <ScalarVariable name="theta_hat_start[5]" valueReference="77" description="Initial estimate of theta = [m+X_udot, m z_G, I, |d_t1|, |d_r1|, |d_r2|, W-B, z_G W]" causality="parameter" variability="fixed" initial="exact">
      <Real unit="kg.m2" start="238.0"/>
    </ScalarVariable>
    <ScalarVariable name="theta_hat_start[6]" valueReference="78" description="Initial estimate of theta = [m+X_udot, m z_G, I, |d_t1|, |d_r1|, |d_r2|, W-B, z_G W]" causality="parameter" variability="fixed" initial="exact">
      <Real unit="kg.m2/s" start="195.5"/>
    </ScalarVariable>
    <ScalarVariable name="theta_hat_start[7]" valueReference="79" description="Initial estimate of theta = [m+X_udot, m z_G, I, |d_t1|, |d_r1|, |d_r2|, W-B, z_G W]" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N" start="1.7656857902861929"/>
    </ScalarVariable>
    <ScalarVariable name="theta_hat_start[8]" valueReference="80" description="Initial estimate of theta = [m+X_udot, m z_G, I, |d_t1|, |d_r1|, |d_r2|, W-B, z_G W]" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N.m" start="52.115625"/>
    </ScalarVariable>
    <ScalarVariable name="F_max" valueReference="81" description="Thruster limit |F_i| &lt;= F_max used by allocators 1-3 (the pseudoinverse, allocator 0, ignores it); the plant&apos;s default is the same 100 N" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N" start="100.0" min="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="F_th[1]" valueReference="82" description="Commanded thruster forces (thrusters 1-4 horizontal, 5-8 vertical)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="F_th[2]" valueReference="83" description="Commanded thruster forces (thrusters 1-4 horizontal, 5-8 vertical)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="F_th[3]" valueReference="84" description="Commanded thruster forces (thrusters 1-4 horizontal, 5-8 vertical)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="F_th[4]" valueReference="85" description="Commanded thruster forces (thrusters 1-4 horizontal, 5-8 vertical)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="F_th[5]" valueReference="86" description="Commanded thruster forces (thrusters 1-4 horizontal, 5-8 vertical)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="F_th[6]" valueReference="87" description="Commanded thruster forces (thrusters 1-4 horizontal, 5-8 vertical)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="F_th[7]" valueReference="88" description="Commanded thruster forces (thrusters 1-4 horizontal, 5-8 vertical)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="F_th[8]" valueReference="89" description="Commanded thruster forces (thrusters 1-4 horizontal, 5-8 vertical)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="tau[1]" valueReference="90" description="Generalized force demanded by the control law (21)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="tau[2]" valueReference="91" description="Generalized force demanded by the control law (21)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="tau[3]" valueReference="92" description="Generalized force demanded by the control law (21)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="tau[4]" valueReference="93" description="Generalized force demanded by the control law (21)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N.m"/>
    </ScalarVariable>
    <ScalarVariable name="tau[5]" valueReference="94" description="Generalized force demanded by the control law (21)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N.m"/>
    </ScalarVariable>
    <ScalarVariable name="tau[6]" valueReference="95" description="Generalized force demanded by the control law (21)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N.m"/>
    </ScalarVariable>
    <ScalarVariable name="tau_alloc[1]" valueReference="96" description="Generalized force the allocation delivers, E diag(health) F_th" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="tau_alloc[2]" valueReference="97" description="Generalized force the allocation delivers, E diag(health) F_th" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="tau_alloc[3]" valueReference="98" description="Generalized force the allocation delivers, E diag(health) F_th" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="tau_alloc[4]" valueReference="99" description="Generalized force the allocation delivers, E diag(health) F_th" causality="output" variability="continuous" initial="calculated">
      <Real unit="N.m"/>
    </ScalarVariable>
    <ScalarVariable name="tau_alloc[5]" valueReference="100" description="Generalized force the allocation delivers, E diag(health) F_th" causality="output" variability="continuous" initial="calculated">
      <Real unit="N.m"/>
    </ScalarVariable>
    <ScalarVariable name="tau_alloc[6]" valueReference="101" description="Generalized force the allocation delivers, E diag(health) F_th" causality="output" variability="continuous" initial="calculated">
      <Real unit="N.m"/>
    </ScalarVariable>
    <ScalarVariable name="region_f" valueReference="102" description="Region function f (&lt;= 0 inside the region)" causality="output" variability="continuous" initial="calculated">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="theta_hat[1]" valueReference="103" description="Current parameter estimate theta_hat" causality="output" variability="continuous" initial="calculated">
      <Real unit="kg"/>
    </ScalarVariable>
    <ScalarVariable name="theta_hat[2]" valueReference="104" description="Current parameter estimate theta_hat" causality="output" variability="continuous" initial="calculated">
      <Real unit="kg.m"/>
    </ScalarVariable>
    <ScalarVariable name="theta_hat[3]" valueReference="105" description="Current parameter estimate theta_hat" causality="output" variability="continuous" initial="calculated">
      <Real unit="kg.m2"/>
    </ScalarVariable>
    <ScalarVariable name="theta_hat[4]" valueReference="106" description="Current parameter estimate theta_hat" causality="output" variability="continuous" initial="calculated">
      <Real unit="kg/m"/>
    </ScalarVariable>
    <ScalarVariable name="theta_hat[5]" valueReference="107" description="Current parameter estimate theta_hat" causality="output" variability="continuous" initial="calculated">
      <Real unit="kg.m2"/>
    </ScalarVariable>
    <ScalarVariable name="theta_hat[6]" valueReference="108" description="Current parameter estimate theta_hat" causality="output" variability="continuous" initial="calculated">
      <Real unit="kg.m2/s"/>
    </ScalarVariable>
    <ScalarVariable name="theta_hat[7]" valueReference="109" description="Current parameter estimate theta_hat" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="theta_hat[8]" valueReference="110" description="Current parameter estimate theta_hat" causality="output" variability="continuous" initial="calculated">
      <Real unit="N.m"/>
    </ScalarVariable>
    <ScalarVariable name="allocation_wrench_error" valueReference="111" description="Euclidean norm of tau_alloc - tau (N and N.m mixed): 0 when the allocation is exact" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="reference" valueReference="112" description="Source of the reference: 0 = the eta_d inputs, 1 = the scenario path built in" causality="parameter" variability="fixed" initial="exact">
      <Integer start="0" min="0" max="1"/>
    </ScalarVariable>
    <ScalarVariable name="allocator" valueReference="113" description="Thrust allocation: 0 = weighted pseudoinverse (paper eq. 20), 1 = saturation-weighted (Remark 4), 2 = l-infinity minimax (Remark 2), 3 = box-constrained least squares |F_i| &lt;= F_max (docs/allocation.md)" causality="parameter" variability="fixed" initial="exact">
      <Integer start="0" min="0" max="3"/>
    </ScalarVariable>
    <ScalarVariable name="allocation_status" valueReference="114" description="0 ok, 1 a thruster command at or beyond F_max (allocators 1-3), 2 healthy thrusters do not span 6 DOF (least squares), 3 no healthy thruster" causality="output" variability="discrete" initial="calculated">
      <Integer/>
    </ScalarVariable>
    <ScalarVariable name="inside_region" valueReference="115" description="True when region_f &lt;= 0" causality="output" variability="discrete" initial="calculated">
      <Boolean/>
    </ScalarVariable>
    <ScalarVariable name="law" valueReference="116" description="Control law: 0 = the paper&apos;s law (21)-(22); 1 = the robust region law (feed-forward faded inside the region, bounded region error, projected estimates, adaptation conditionally integrated while tau is not delivered, commands within F_max, estimated steady disturbance; docs/controller.md)" causality="parameter" variability="fixed" initial="exact">
      <Integer start="0" min="0" max="1"/>
    </ScalarVariable>
    <ScalarVariable name="fade_band" valueReference="117" description="Law 1: the path feed-forward fades from full at the region boundary (f = 0) to none at f = -fade_band (units of f: m2 for positions); &gt; 0" causality="parameter" variability="fixed" initial="exact">
      <Real start="0.02" min="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="region_error_max" valueReference="118" description="Law 1: bound of the region error |e_B| (the velocity the region term may demand, for region_scale = 1)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m/s" start="0.2" min="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="theta_min[1]" valueReference="119" description="Law 1: lower bounds of theta_hat (projection)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="kg" start="93.69706224769784"/>
    </ScalarVariable>
    <ScalarVariable name="theta_min[2]" valueReference="120" description="Law 1: lower bounds of theta_hat (projection)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="kg.m" start="3.125"/>
    </ScalarVariable>
    <ScalarVariable name="theta_min[3]" valueReference="121" description="Law 1: lower bounds of theta_hat (projection)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="kg.m2" start="2.3144850905069045"/>
    </ScalarVariable>
    <ScalarVariable name="theta_min[4]" valueReference="122" description="Law 1: lower bounds of theta_hat (projection)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="kg/m" start="124.0"/>
    </ScalarVariable>
    <ScalarVariable name="theta_min[5]" valueReference="123" description="Law 1: lower bounds of theta_hat (projection)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="kg.m2" start="140.0"/>
    </ScalarVariable>
    <ScalarVariable name="theta_min[6]" valueReference="124" description="Law 1: lower bounds of theta_hat (projection)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="kg.m2/s" start="115.0"/>
    </ScalarVariable>
    <ScalarVariable name="theta_min[7]" valueReference="125" description="Law 1: lower bounds of theta_hat (projection)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N" start="1.0386387001683488"/>
    </ScalarVariable>
    <ScalarVariable name="theta_min[8]" valueReference="126" description="Law 1: lower bounds of theta_hat (projection)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N.m" start="30.65625"/>
    </ScalarVariable>
    <ScalarVariable name="theta_max[1]" valueReference="127" description="Law 1: upper bounds of theta_hat (projection)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="kg" start="281.09118674309354"/>
    </ScalarVariable>
    <ScalarVariable name="theta_max[2]" valueReference="128" description="Law 1: upper bounds of theta_hat (projection)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="kg.m" start="9.375"/>
    </ScalarVariable>
    <ScalarVariable name="theta_max[3]" valueReference="129" description="Law 1: upper bounds of theta_hat (projection)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="kg.m2" start="6.943455271520714"/>
    </ScalarVariable>
    <ScalarVariable name="theta_max[4]" valueReference="130" description="Law 1: upper bounds of theta_hat (projection)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="kg/m" start="372.0"/>
    </ScalarVariable>
    <ScalarVariable name="theta_max[5]" valueReference="131" description="Law 1: upper bounds of theta_hat (projection)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="kg.m2" start="420.0"/>
    </ScalarVariable>
    <ScalarVariable name="theta_max[6]" valueReference="132" description="Law 1: upper bounds of theta_hat (projection)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="kg.m2/s" start="345.0"/>
    </ScalarVariable>
    <ScalarVariable name="theta_max[7]" valueReference="133" description="Law 1: upper bounds of theta_hat (projection)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N" start="3.1159161005050464"/>
    </ScalarVariable>
    <ScalarVariable name="theta_max[8]" valueReference="134" description="Law 1: upper bounds of theta_hat (projection)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N.m" start="91.96875"/>
    </ScalarVariable>
    <ScalarVariable name="disturbance_gain[1]" valueReference="135" description="Law 1: adaptation gain of the earth-frame disturbance estimate (north, east, down; N^2/(m/s)/s)" causality="parameter" variability="fixed" initial="exact">
      <Real start="300.0" min="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="disturbance_gain[2]" valueReference="136" description="Law 1: adaptation gain of the earth-frame disturbance estimate (north, east, down; N^2/(m/s)/s)" causality="parameter" variability="fixed" initial="exact">
      <Real start="300.0" min="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="disturbance_gain[3]" valueReference="137" description="Law 1: adaptation gain of the earth-frame disturbance estimate (north, east, down; N^2/(m/s)/s)" causality="parameter" variability="fixed" initial="exact">
      <Real start="300.0" min="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="disturbance_max" valueReference="138" description="Law 1: bound of each component of the disturbance estimate" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N" start="60.0" min="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="disturbance_band" valueReference="139" description="Law 1: the disturbance estimate adapts where f &gt;= -disturbance_band kappa_r^2 (0: outside the region only, 1: everywhere), in [0, 1]" causality="parameter" variability="fixed" initial="exact">
      <Real start="1.0" min="0.0" max="1.0"/>
    </ScalarVariable>
    <ScalarVariable name="disturbance_hat[1]" valueReference="140" description="Law 1: estimated steady disturbance force in the earth frame (north, east, down), compensated in tau; 0 with law 0" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="disturbance_hat[2]" valueReference="141" description="Law 1: estimated steady disturbance force in the earth frame (north, east, down), compensated in tau; 0 with law 0" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="disturbance_hat[3]" valueReference="142" description="Law 1: estimated steady disturbance force in the earth frame (north, east, down), compensated in tau; 0 with law 0" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="region_margin" valueReference="143" description="Law 1: the law&apos;s boundary lies this fraction of kappa_r inside the region (kappa_law = kappa_r (1 - region_margin)), so that the vehicle, which rides the law&apos;s boundary, stays inside the region; in [0, 0.5]" causality="parameter" variability="fixed" initial="exact">
      <Real start="0.02" min="0.0" max="0.5"/>
    </ScalarVariable>
    <ScalarVariable name="approach_deceleration" valueReference="145" description="Law 1: the region term demands at most the approach speed sqrt(2 a d) at a distance d outside the law&apos;s boundary, from which this deceleration a stops the vehicle at the boundary (for region_scale = 1); finite and &gt; 0" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m/s2" start="0.05" min="0.0"/>
    </ScalarVariable>
  </ModelVariables>
  <ModelStructure>
    <Outputs>
      <Unknown index="83" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56"/>
      <Unknown index="84" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56"/>
      <Unknown index="85" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56"/>
      <Unknown index="86" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56"/>
      <Unknown index="87" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56"/>
      <Unknown index="88" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56"/>
      <Unknown index="89" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56"/>
      <Unknown index="90" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56"/>
      <Unknown index="91" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56"/>
      <Unknown index="92" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56"/>
      <Unknown index="93" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56"/>
      <Unknown index="94" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56"/>
      <Unknown index="95" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56"/>
      <Unknown index="96" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56"/>
      <Unknown index="97" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56"/>
      <Unknown index="98" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56"/>
      <Unknown index="99" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56"/>
      <Unknown index="100" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56"/>
      <Unknown index="101" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56"/>
      <Unknown index="102" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56"/>
      <Unknown index="103" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56"/>
      <Unknown index="104" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56"/>
      <Unknown index="105" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56"/>
      <Unknown index="106" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56"/>
      <Unknown index="107" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56"/>
      <Unknown index="108" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56"/>
      <Unknown index="109" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56"/>
      <Unknown index="110" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56"/>
      <Unknown index="111" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56"/>
      <Unknown index="112" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56"/>
      <Unknown index="115" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56"/>
      <Unknown index="116" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56"/>
      <Unknown index="141" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56"/>
      <Unknown index="142" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56"/>
      <Unknown index="143" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56"/>
    </Outputs>
    <InitialUnknowns>
      <Unknown index="83"/>
      <Unknown index="84"/>
      <Unknown index="85"/>
      <Unknown index="86"/>
      <Unknown index="87"/>
      <Unknown index="88"/>
      <Unknown index="89"/>
      <Unknown index="90"/>
      <Unknown index="91"/>
      <Unknown index="92"/>
      <Unknown index="93"/>
      <Unknown index="94"/>
      <Unknown index="95"/>
      <Unknown index="96"/>
      <Unknown index="97"/>
      <Unknown index="98"/>
      <Unknown index="99"/>
      <Unknown index="100"/>
      <Unknown index="101"/>
      <Unknown index="102"/>
      <Unknown index="103"/>
      <Unknown index="104"/>
      <Unknown index="105"/>
      <Unknown index="106"/>
      <Unknown index="107"/>
      <Unknown index="108"/>
      <Unknown index="109"/>
      <Unknown index="110"/>
      <Unknown index="111"/>
      <Unknown index="112"/>
      <Unknown index="115"/>
      <Unknown index="116"/>
      <Unknown index="141"/>
      <Unknown index="142"/>
      <Unknown index="143"/>
    </InitialUnknowns>
  </ModelStructure>
</fmiModelDescription>
