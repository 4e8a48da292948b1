% The paper's closed loop in GNU Octave: the same plain loop as closed_loop.sci (Scilab),
% line for line, in Octave's syntax. Written from docs/method.md (§1-2 the plant and Θ,
% §3 the trajectory and the kinematic rule, §4 the disturbance, §5 the control cycle,
% §6 the metrics) for the controllers rfpt-maidcr and pd on the coupled van der Pol
% pair, scenarios "nominal" and "disturbed".
%
% The plant is stepped exactly as MuJoCo 2.2.2 steps models/coupled_vdp.xml (Euler,
% h = 1e-4 s, no damping, no armature, no gravity along the rails), so that its rms_e
% is `rfptbench run`'s to the last digits:
%   qacc   = (qfrc_passive - qfrc_bias + qfrc_applied + qfrc_actuator) .* (1 ./ m)
%            (mj_fwdAcceleration; mj_solveM multiplies by the inverse of the diagonal of
%            the LDL factorisation, which for this model is 1/m exactly; qfrc_bias is 0)
%   qvel  += h * qacc;  qpos += h * qvel      (mj_Euler: semi-implicit)
% with qfrc_passive = -(eq. 1's non-inertial terms), written by rfptbench's mjcb_passive,
% qfrc_applied = Fd and qfrc_actuator = F (gear 1). The realised q̈ fed to the next
% cycle is that qacc.
%
% Usage (tools/bench_peers.py):
%   octave-cli --norc --no-history -q --path bench/peers --eval "closed_loop('pd', 'nominal', 0.2)"
% prints one line, "peer=octave controller=... scenario=... cycles=N loop_s=T rms_e=..."
% with T the wall time of the loop alone (tic/toc), and ends in an error (exit 1) on a bad
% argument.

function closed_loop(controller, scenario, duration)
  if ~any(strcmp(controller, {'rfpt-maidcr', 'pd'}))
    error('closed_loop: unknown controller "%s" (rfpt-maidcr or pd)', controller);
  end
  if ~any(strcmp(scenario, {'nominal', 'disturbed'}))
    error('closed_loop: unknown scenario "%s" (nominal or disturbed)', scenario);
  end
  if ~(duration > 0) || duration == Inf
    error('closed_loop: the duration must be a positive number of seconds, not %g', duration);
  end
  rfpt = strcmp(controller, 'rfpt-maidcr');
  disturbed = strcmp(scenario, 'disturbed');

  % Plant, eq. 1 with the true parameters (method §1)
  m    = [10; 15];        % [kg]
  mu   = [1; 2];          % [N s/m^3]
  c    = [3; 3];          % [m^2]
  k    = [100; 120];      % [N/m]
  beta = [1; 2];          % [N/m^3]
  lam  = [2; 3];          % [N/m^5]
  minv = 1 ./ m;          % MuJoCo's inverse mass (see the header)
  h = 1e-4;               % time step [s]
  N = round(duration / h);  % control cycles n = 0 ... N-1 (method §3)

  % Θ = [m1 mu1 mu1*c1 k1 beta1 lambda1 m2 ...] (method §2)
  theta_true = [10; 1; 3; 100; 1; 2; 15; 2; 6; 120; 2; 3];
  theta = [5; 2; 7; 110; 0.9; 1.5; 5; 2; 7; 110; 3; 4];  % the initial model
  m0 = theta([1; 7]);     % pd's masses

  % Gains (method §3 and §5)
  Lambda = 10; K1 = Lambda^2; K2 = 2*Lambda;
  Kc = -1e6; Bc = 1; Ac = 1e-8;     % RFPT
  alpha = 5; epsilon = 1e-6;        % modified AIDCR

  q = zeros(2, 1); qd = zeros(2, 1);
  qdd = zeros(2, 1);      % the acceleration realised in the previous cycle
  r = zeros(2, 1);        % the previous cycle's acceleration command
  qp = zeros(2, 1); qdp = zeros(2, 1);  % the previous cycle's q and q̇
  F = zeros(2, 1); Fd = zeros(2, 1); fp = zeros(2, 1);
  sum_e2 = 0; max_e = 0; sum_F2 = 0;

  t0 = tic();
  for n = 0:N-1
    t = n*h;
    % 1. Nominal trajectory (method §3) and its analytic derivatives
    s1 = sin(t); c1 = cos(t); s23 = sin(2.3*t); c23 = cos(2.3*t);
    s17 = sin(1.7*t); c17 = cos(1.7*t); s31 = sin(3.1*t); c31 = cos(3.1*t);
    qN   = [s1 + 0.3*s23; 0.8*c17 + 0.2*s31];
    qdN  = [c1 + 0.3*2.3*c23; -0.8*1.7*s17 + 0.2*3.1*c31];
    qddN = [-s1 - 0.3*2.3*2.3*s23; -0.8*1.7*1.7*c17 - 0.2*3.1*3.1*s31];
    if n == 0             % the run starts on the trajectory
      q = qN; qd = qdN;
    end

    % Disturbance (method §4), unknown to the controller
    if disturbed && t >= 4 && t < 8
      w = sin(pi*(t - 4)/4);
      Fd = [w*(30*sin(3*t)); w*(-40*cos(2*t))];
    else
      Fd = [0; 0];
    end

    % Controller (method §5)
    e = qN - q; ed = qdN - qd;
    if rfpt
      rd = qddN + K1*e + K2*ed;
      if n == 0
        rn = rd;
      else
        % 2. RFPT (eq. 6): deform the previous command against the response error
        hv = qdd - rd;
        nh = sqrt(hv(1)*hv(1) + hv(2)*hv(2));
        if nh == 0
          rn = r;
        else
          B = Bc*(Ac*nh/(1 + abs(Ac*nh)));
          rn = (1 + B)*r + B*Kc/nh*hv;
        end
        % 3. Modified AIDCR (eqs. 5, 7): Θ̂ from cycle n-1's regressor and residual
        rr = qp(1)*qp(1) + qp(2)*qp(2);
        Y = zeros(2, 12);
        for i = 1:2
          q3 = qp(i)*qp(i)*qp(i);
          Y(i, 6*(i-1)+(1:6)) = [qdd(i), qdp(i)*rr, -qdp(i), qp(i), q3, q3*qp(i)*qp(i)];
        end
        b = theta([1; 7]) .* (r - qdd);
        for i = 2:size(Y, 1)  % Gram-Schmidt over the rows in order, b carried along
          for j = 1:i-1
            cij = (Y(j, :)*Y(i, :)') / (Y(j, :)*Y(j, :)' + epsilon);
            Y(i, :) = Y(i, :) - cij*Y(j, :);
            b(i) = b(i) - cij*b(j);
          end
        end
        for i = 1:size(Y, 1)
          theta = theta + (h*alpha*b(i)/(Y(i, :)*Y(i, :)' + epsilon)) * Y(i, :)';
        end
      end
      % 4. F = Y(q, q̇, r) Θ̂
      rr = q(1)*q(1) + q(2)*q(2);
      for i = 1:2
        q3 = q(i)*q(i)*q(i);
        F(i) = [rn(i), qd(i)*rr, -qd(i), q(i), q3, q3*q(i)*q(i)] * theta(6*(i-1)+(1:6));
      end
      r = rn; qp = q; qdp = qd;
    else
      F = m0 .* (K1*e + K2*ed);    % pd
    end

    % Metrics (method §6)
    e2 = e(1)*e(1) + e(2)*e(2);
    sum_e2 = sum_e2 + e2;
    max_e = max([max_e, abs(e(1)), abs(e(2))]);
    F2 = F(1)*F(1) + F(2)*F(2);
    sum_F2 = sum_F2 + F2;

    % Plant: one MuJoCo Euler step of eq. 1
    rr = q(1)*q(1) + q(2)*q(2);
    for i = 1:2
      q3 = q(i)*q(i)*q(i);
      fp(i) = mu(i)*(rr - c(i))*qd(i) + k(i)*q(i) + beta(i)*q3 + lam(i)*q3*q(i)*q(i);
    end
    qdd = (-fp + Fd + F) .* minv;
    qd = qd + h*qdd;
    q = q + h*qd;
  end
  loop_s = toc(t0);

  d = theta - theta_true;
  printf('peer=octave controller=%s scenario=%s cycles=%d loop_s=%.9g rms_e=%.17g max_e=%.17g rms_F=%.17g theta_err=%.17g\n', ...
         controller, scenario, N, loop_s, sqrt(sum_e2/N), max_e, sqrt(sum_F2/N), sqrt(d'*d));
end
