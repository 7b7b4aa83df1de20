% quadcopter_ne.m: the paper's Newton-Euler quadcopter model (Bhatia, Jiang and Zhen,
% Eq. 11-14 with drag, Eq. 31), errata corrected as in quadsim's docs/model.md, flown
% open loop from a rotor-speed table and integrated with ode45 at tight tolerance.
%
%   octave-cli quadcopter_ne.m INPUTS.csv TRAJECTORY.csv x0 y0 z0
%
% INPUTS.csv is what `quadsim run SCENARIO --export-inputs INPUTS.csv` writes: a header
% t,w1,w2,w3,w4, then rows of time [s] and rotor speeds [rad/s]. Between rows the speeds
% run linearly, as quadsim's motors do over a tick. The vehicle starts level and at rest
% at (x0, y0, z0) [m]. TRAJECTORY.csv gets t,x,y,z,vx,vy,vz,phi,theta,psi,p,q,r at the
% table's times: `quadsim compare SCENARIO --against TRAJECTORY.csv`.
%
% Notation: xi = (x, y, z) in the inertial frame, eta = (phi, theta, psi) ZYX Euler
% angles, nu = (p, q, r) body rates; rotors 1..4 on +x, -y, -x, +y, 1 and 3 counter-
% clockwise (docs/conventions.md). The errata that matter here:
%   E3  the rotors' gyroscopic term is -nu x (I_m omega_Gamma e_z), and accelerating the
%       rotors reacts on the yaw, -I_m d(omega_Gamma)/dt;
%   E6  the drag is -A xi_dot in the inertial frame;
%   E7  tau_phi = l k (w4^2 - w2^2), tau_theta = l k (w3^2 - w1^2).
% The rotational dynamics are written in body rates (Eq. 14 corrected), so that eta_dot
% = W(eta)^-1 nu is the only place the Euler angles' kinematics enter.
%
% The rotor speeds are piecewise linear, so their slope, and with it the yaw reaction
% -I_m d(omega_Gamma)/dt, jumps at every row: no integrator step may straddle that. So
% the state carries r~ = r + I_m omega_Gamma / I_zz in place of the yaw rate r (the body's
% and the rotors' angular momentum about z_B, over I_zz); its derivative has no
% d(omega_Gamma)/dt, the right-hand side is continuous, and one ode45 call integrates the
% whole flight, in steps of one row.

1;

function p = airframe()
  % quadsim's default airframe (docs/conventions.md: Luukkonen 2011).
  p.m = 0.468;                          % [kg]
  p.g = 9.81;                           % [m/s^2]
  p.l = 0.225;                          % arm length [m]
  p.k = 2.980e-6;                       % thrust coefficient [N s^2]
  p.b = 1.140e-7;                       % drag torque coefficient [N m s^2]
  p.Im = 3.357e-5;                      % rotor inertia [kg m^2]
  p.Ivec = [4.856e-3; 4.856e-3; 8.801e-3];  % principal inertias Ixx, Iyy, Izz [kg m^2]
  p.A = [0.25; 0.25; 0.25];             % linear drag A_x, A_y, A_z [kg/s]
end

function w = rotor_speeds(t_table, w_table, t)
  % Linear between the rows around t. ode45 asks for times close to the last ones, so
  % the row is found by walking from where the last search ended.
  persistent i;
  if isempty(i) || i >= numel(t_table), i = 1; end
  while i > 1 && t < t_table(i), i = i - 1; end
  while i < numel(t_table) - 1 && t >= t_table(i + 1), i = i + 1; end
  f = (t - t_table(i)) / (t_table(i + 1) - t_table(i));
  w = (w_table(i, :) + f * (w_table(i + 1, :) - w_table(i, :)))';
end

function dx = newton_euler(t, x, t_table, w_table, p)
  % x = [xi; xi_dot; eta; p; q; r~].
  w = rotor_speeds(t_table, w_table, t);
  omega_Gamma = w(1) - w(2) + w(3) - w(4);
  eta = x(7:9);
  nu = [x(10); x(11); x(12) - p.Im * omega_Gamma / p.Ivec(3)];
  w2 = w .^ 2;
  T = p.k * sum(w2);                                            % Eq. (8)
  h = p.Im * omega_Gamma;                                       % the rotors' momentum about z_B
  tau = [p.l * p.k * (w2(4) - w2(2)) - nu(2) * h;               % E7, and E3: -nu x (h e_z)
         p.l * p.k * (w2(3) - w2(1)) + nu(1) * h;
         -p.b * (w2(1) - w2(2) + w2(3) - w2(4))];               % Eq. (7), (9); -I_m omega_Gamma_dot is in r~
  Inu = p.Ivec .* nu;
  gyro = [nu(2) * Inu(3) - nu(3) * Inu(2); nu(3) * Inu(1) - nu(1) * Inu(3); nu(1) * Inu(2) - nu(2) * Inu(1)];
  nu_dot = (tau - gyro) ./ p.Ivec;                              % Eq. (14), corrected: I nu_dot = tau - nu x I nu
  c = cos(eta); s = sin(eta); t2 = s(2) / c(2);
  z_B = [c(1) * s(2) * c(3) + s(1) * s(3); c(1) * s(2) * s(3) - s(1) * c(3); c(1) * c(2)];  % R e_z, R = Rz Ry Rx
  xi_ddot = [0; 0; -p.g] + (z_B * T - p.A .* x(4:6)) / p.m;    % Eq. (11), E6
  eta_dot = [nu(1) + (s(1) * nu(2) + c(1) * nu(3)) * t2;        % W(eta)^-1 nu
             c(1) * nu(2) - s(1) * nu(3);
             (s(1) * nu(2) + c(1) * nu(3)) / c(2)];
  dx = [x(4:6); xi_ddot; eta_dot; nu_dot];
end

args = argv();
if numel(args) != 5
  error('usage: octave-cli quadcopter_ne.m INPUTS.csv TRAJECTORY.csv x0 y0 z0');
end
table = dlmread(args{1}, ',', 1, 0);
t = table(:, 1); w = table(:, 2:5);
p = airframe();
w0 = w(1, :)';
x0 = [str2double(args{3}); str2double(args{4}); str2double(args{5}); zeros(8, 1); ...
      p.Im * (w0(1) - w0(2) + w0(3) - w0(4)) / p.Ivec(3)];     % r = 0 at rest
% Steps of exactly one row (the exported table's rows are one physics tick apart): no
% step straddles a kink of the rotor speeds, and within a row the solution is smooth.
h = min(diff(t));
options = odeset('RelTol', 1e-12, 'AbsTol', 1e-14, 'InitialStep', h, 'MaxStep', h);
[~, x] = ode45(@(s, y) newton_euler(s, y, t, w, p), t, x0, options);
omega_Gamma = w(:, 1) - w(:, 2) + w(:, 3) - w(:, 4);
x(:, 12) = x(:, 12) - p.Im * omega_Gamma / p.Ivec(3);           % r from r~
out = [t, x];
fid = fopen(args{2}, 'w');
fprintf(fid, 't,x,y,z,vx,vy,vz,phi,theta,psi,p,q,r\n');
fprintf(fid, [repmat('%.17g,', 1, 12), '%.17g\n'], out');
fclose(fid);
