// MET 2.0 (core/atmosphere/met.hpp) against every test value of
// /work/shared/nesc/orbital/MET.md §9, plus physical checks of the behaviour
// MET.md §4 describes. See docs/met.md for the achieved agreement.
//
// Tolerances:
//  - Values MET.md prints with a few digits (TM02 sample §9.1, EAGLE §9.3,
//    NESC-epoch values §9.4) are checked to half a unit in the last printed
//    digit (expect_printed), i.e. exactly to the printed precision.
//  - JEOD regression rows (§9.2) are printed with 16-17 digits, more than an
//    independent implementation with a different operation order can repeat
//    (about 40 quadrature nodes, pow/exp/atan round-off). They are checked to
//    kJeodRelTol = 1e-13 relative (~450 ulp); the achieved worst case is
//    about 4e-15 (docs/met.md).
#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdlib>
#include <limits>
#include <string>
#include <utility>

#include "core/atmosphere/met.hpp"

using namespace sixdof;

namespace {
constexpr double kPi = 3.14159265358979323846;
constexpr double kDeg = kPi / 180.0;
constexpr double kJeodRelTol = 1e-13;

// Half a unit in the last digit of a number printed as text ("1031.207",
// "0.3289E+14", "-11.040", "6.47341420e-12").
double half_unit_of_print(const std::string& s) {
  std::string mant = s;
  int exp10 = 0;
  const auto epos = s.find_first_of("eE");
  if (epos != std::string::npos) {
    mant = s.substr(0, epos);
    exp10 = std::atoi(s.c_str() + epos + 1);
  }
  const auto dot = mant.find('.');
  const int decimals = dot == std::string::npos ? 0 : static_cast<int>(mant.size() - dot - 1);
  return 0.5 * std::pow(10.0, exp10 - decimals);
}

#define EXPECT_PRINTED(actual, printed)                                                        \
  do {                                                                                         \
    const std::string p_ = #printed;                                                           \
    EXPECT_NEAR((actual), std::strtod(p_.c_str(), nullptr), half_unit_of_print(p_) * (1 + 1e-9)) \
        << "printed value " << p_;                                                             \
  } while (0)

void expect_rel(double actual, double expected, double tol, const std::string& what) {
  EXPECT_LE(std::fabs(actual / expected - 1.0), tol) << what << ": ours " << actual << " expected " << expected;
}

// The ECEF Sun direction that reproduces a state's declination and hour angle
// at east longitude lon (§4.2.3 inverted).
std::array<double, 3> sun_ecef_of(const MetState& s, double lon) {
  const double subsolar = lon - s.solar_hour_angle_rad;
  const double c = std::cos(s.solar_declination_rad);
  return {c * std::cos(subsolar), c * std::sin(subsolar), std::sin(s.solar_declination_rad)};
}

MetInputs tm02_sample() {
  MetInputs in;
  in.variant = MetVariant::V2_0;
  in.altitude_m = 350e3;
  in.geodetic_latitude_rad = 45.0 * kDeg;
  in.longitude_rad = -120.0 * kDeg;
  const MetUtc u = met_utc_from_calendar(1969, 1, 20, 19, 11, 0.0);
  in.year = u.year;
  in.day_of_year = u.day_of_year;
  in.utc_seconds = u.utc_seconds;
  in.f107_sfu = 136.0;
  in.f107_average_sfu = 155.0;
  in.ap = 9.0;
  in.geomagnetic_index = MetGeomagneticIndex::Ap;
  return in;
}

// JEOD regression runs (MET.md §9.2): ap 20.3, F10 = F10B = 230.
MetInputs jeod_run(int day_of_year, int year, double utc_seconds, double lat_rad, double lon_rad) {
  MetInputs in;
  in.variant = MetVariant::Jeod;
  in.year = year;
  in.day_of_year = day_of_year;
  in.utc_seconds = utc_seconds;
  in.geodetic_latitude_rad = lat_rad;
  in.longitude_rad = lon_rad;
  in.f107_sfu = 230.0;
  in.f107_average_sfu = 230.0;
  in.ap = 20.3;
  return in;
}
MetInputs jeod_t01() { return jeod_run(1, 1995, 1.0, 0.4965461721923867, -1.405513646631034); }
MetInputs jeod_t02() { return jeod_run(1, 2000, 5508.0, 0.9599310885968813, 0.7853981633974483); }

// MET.md §9.2 (a) RUN_T01_MET_VER: 12 columns as printed
constexpr std::array<std::array<double, 12>, 11> kRunT01MetVer{{
    {140, 1379.074105237556, 670.3252827814381, 4.304924797903701e-09, 0.0009480205646333543, 25.30813524295847, 6.562232141615078e+16, 9173730425976096, 2.597748862919512e+16, 227845944201255.7, 19815420341851.39, 1},
    {138, 1379.074105237556, 643.6454929500769, 4.929228072925611e-09, 0.001037869160319179, 25.41615052598466, 7.52534421150509e+16, 1.066528953495205e+16, 2.858445624204748e+16, 272232212157002.2, 20602359933541.58, 1},
    {136, 1379.074105237556, 616.24425097367, 5.687731881254846e-09, 0.001141622374200921, 25.5267932049566, 8.691203288634613e+16, 1.249503706790939e+16, 3.161981396762449e+16, 328165912180918.4, 21471843109714.31, 1},
    {134, 1379.074105237556, 588.1931269420666, 6.618429736701458e-09, 0.001262346305431602, 25.64030165473898, 1.011607745899187e+17, 1.476288776708705e+16, 3.517974302121447e+16, 399480019579944.6, 22435891726993.98, 1},
    {132, 1379.074105237556, 559.5796571938923, 7.772498578040231e-09, 0.001403961339385338, 25.7569334473472, 1.187563699820756e+17, 1.760528442903251e+16, 3.938742057267214e+16, 491568119627581.2, 23508652470918.3, 1},
    {130, 1379.074105237556, 530.506825656962, 9.219752108162039e-09, 0.001571533407715204, 25.87696498641625, 1.407302118390866e+17, 2.121125921401459e+16, 4.440222304215308e+16, 612144689917322.5, 24706870620692.12, 1},
    {128, 1379.074105237556, 501.0918248538779, 1.105675998282443e-08, 0.001771687220533387, 26.00069055329422, 1.685088377998539e+17, 2.584685224381632e+16, 5.043269167228252e+16, 772441870886877.8, 26050502278145.85, 1},
    {126, 1379.074105237556, 471.4641838472012, 1.341916024936682e-08, 0.00201320324425482, 26.12842063354756, 2.040971332614482e+17, 3.189296857163703e+16, 5.77550675202042e+16, 989134760644956.9, 27563511548293.96, 1},
    {124, 1379.074105237556, 441.7713284015117, 1.650040764011092e-08, 0.002307896299076857, 26.26047905701966, 2.503580100190224e+17, 3.990459792590559e+16, 6.673899815137157e+16, 1287489353286459, 29274589571094.2, 1},
    {122, 1379.074105237556, 412.3350709912647, 2.057293493346911e-08, 0.002671872885459328, 26.39717614856634, 3.113273242966623e+17, 5.068560234381822e+16, 7.785457617629981e+16, 1705953832903889, 31210718423579.69, 1},
    {120, 1379.074105237556, 383.6122474371802, 2.602079708565878e-08, 0.003127229163093973, 26.53872708554173, 3.927029104326644e+17, 6.540599217310994e+16, 9.169159200877997e+16, 2303661744449840, 33394451856927.72, 1},
}};
// MET.md §9.2 (b) RUN_T02_MET_VER: 11 columns as printed
constexpr std::array<std::array<double, 11>, 19> kRunT02MetVer{{
    {100, 197.2106442078494, 6.571646794438618e-07, 0.03827554910196863, 28.15204, 8.85144362010813e+18, 2.049397893027129e+18, 6.50455297273506e+17, 1.058773627338296e+17, 146069783975411.3, 1},
    {150, 758.3465218644997, 2.346642711457993e-09, 0.0005987840927890452, 24.70990930556945, 3.477688567239032e+16, 4523878254126167, 1.710457620646976e+16, 97325671676129.27, 17030677509583.68, 1},
    {200, 1048.115142534023, 3.646226657847526e-10, 0.0001416850110800382, 22.42618933612165, 4609365942203168, 470971658277595.7, 4694437944054672, 6259596740791.312, 10933950584849.89, 1},
    {250, 1153.600848677321, 1.044117128617107e-10, 4.882326919790158e-05, 20.51184218437603, 1042007860258217, 87352903386309.78, 1927088245138494, 782348530866.115, 8445747049432.28, 1},
    {300, 1196.189592386001, 3.761338295527799e-11, 1.970947394779111e-05, 18.97990864494455, 276974546243241.2, 19329512966889.36, 890227814954367.4, 120094963772.7666, 6869222267485.855, 1},
    {350, 1214.038201196927, 1.543938293604979e-11, 8.739940510101113e-06, 17.83119914993561, 79007472217158.91, 4622330076072.455, 432120644003409.9, 20202420289.25851, 5701652205136.215, 1},
    {400, 1222.100331166816, 6.900325309508664e-12, 4.126330464781945e-06, 16.99179096343797, 23429144945270.24, 1154126536031.834, 215210767316364.1, 3579390722.311786, 4777496281352.013, 1},
    {450, 1226.070217922211, 3.271872289480079e-12, 2.039972756968839e-06, 16.3498606204488, 7135945749288.819, 296958276854.1871, 108988521004858.9, 657872824.0755343, 4234283672817.626, 1},
    {500, 1228.18670378001, 1.641153372616514e-12, 1.061343063686507e-06, 15.79008655336158, 2220892243729.351, 78299513643.78349, 55916251559669.77, 124615261.2176263, 7256388361374.8, 1},
    {550, 1229.39443040751, 8.455412661336107e-13, 5.684500251904336e-07, 15.20409220408793, 704545488066.3385, 21099107137.6358, 29011964115071.5, 24249752.20678212, 6155643328428.98, 7659139569.377259},
    {600, 1230.123952416797, 4.497316725905124e-13, 3.171014444907929e-07, 14.50543857075261, 227508931477.4978, 5801622380.030682, 15208661886672.27, 4839081.575422623, 5236105949922.966, 7349669636.085803},
    {650, 1230.586091444494, 2.471198821832113e-13, 1.856015849625374e-07, 13.62274870527056, 74716146688.4682, 1626261324.687891, 8050630223547.195, 989068.3102522728, 4465142578458.663, 7058466899.793969},
    {700, 1230.890800925069, 1.408349383153774e-13, 1.150685098781945e-07, 12.5256473513036, 24939200900.26621, 464385478.2296297, 4301503353222.367, 206881.8511004724, 3816773380187.76, 6783600981.901513},
    {750, 1231.098646702406, 8.375388308161104e-14, 7.624600871014652e-08, 11.24365280417805, 8456390311.409464, 135010889.0888289, 2319149177575.256, 44253.74504742168, 3270018776492.229, 6523626463.15231},
    {800, 1231.244601175355, 5.231799021000984e-14, 5.4259584060838e-08, 9.870648046612297, 2911635734.851719, 39943986.35791961, 1261375078793.102, 9674.996308207285, 2807790084293.504, 6277376763.976644},
    {850, 1231.349699767891, 3.44973484041922e-14, 4.137266145092341e-08, 8.536510911961257, 1017592758.5144, 12020969.77410499, 691942110219.9552, 2160.693593512181, 2416086524727.949, 6043862029.305999},
    {900, 1231.427052594837, 2.404099311310925e-14, 3.345608297219431e-08, 7.357202964885793, 360865076.2464719, 3678419.010441626, 382751558433.6362, 492.6786060399543, 2083387218477.849, 5822214849.927999},
    {950, 1231.485088618366, 1.76500326887449e-14, 2.824897172425307e-08, 6.397330136939402, 129810005.2889865, 1144077.322582584, 213453766917.1415, 114.646810307738, 1800178409046.652, 5611659326.466334},
    {1000, 1231.529377783616, 1.355728039715842e-14, 2.450174547848765e-08, 5.665615089050159, 47351078.9756294, 361550.6766713494, 119992172029.7776, 27.21433032310129, 1558579820123.181, 5411492165.409597},
}};
// MET.md §9.2 (c) RUN_T01_GRAM_MET: 4 columns as printed
constexpr std::array<std::array<double, 4>, 11> kRunT01GramMet{{
    {450.25, 3.260160189060543e-12, 2.033055634143464e-06, 1226.084281882594},
    {1050, 1.080123564648104e-14, 2.154305920221853e-08, 1231.563691374029},
    {1100, 8.84966086364348e-15, 1.903800354688383e-08, 1231.590638838292},
    {1150, 7.401968386970458e-15, 1.683616587448787e-08, 1231.612061197953},
    {1200, 6.284278506549495e-15, 1.487576301998006e-08, 1231.629280319049},
    {1250, 5.393065103104523e-15, 1.312994368846185e-08, 1231.643260511892},
    {1300, 4.66454790741507e-15, 1.158182958430578e-08, 1231.654715490488},
    {1350, 4.057867059569051e-15, 1.021551651057156e-08, 1231.664180516569},
    {1400, 3.545709954427288e-15, 9.014159715821684e-09, 1231.672061907982},
    {1450, 3.109009433682682e-15, 7.960439866658622e-09, 1231.678671555722},
    {1500, 2.733890747359011e-15, 7.037439141263785e-09, 1231.684251342299},
}};
// MET.md §9.2 (d) RUN_T02_GRAM_MET: 5 columns as printed
constexpr std::array<std::array<double, 5>, 38> kRunT02GramMet{{
    {55, 650, 2.471201695399277e-13, 1.856017737173328e-07, 1230.586090703878},
    {-90, 650, 5.33060862600024e-13, 4.29392757640231e-07, 1440.188672993092},
    {-85, 650, 5.036648541643163e-13, 4.030480243178863e-07, 1424.096876561205},
    {-80, 650, 4.748860861718928e-13, 3.775325424745975e-07, 1407.79236172849},
    {-75, 650, 4.470332452183764e-13, 3.531050787635394e-07, 1391.432174319515},
    {-70, 650, 4.203673501645911e-13, 3.299721473237394e-07, 1375.171246796176},
    {-65, 650, 3.951080555541477e-13, 3.082946435069896e-07, 1359.160462373321},
    {-60, 650, 3.714256646644871e-13, 2.881845902949783e-07, 1343.544784674019},
    {-55, 650, 3.494500711374882e-13, 2.697143596883819e-07, 1328.461409258844},
    {-50, 650, 3.292665717054848e-13, 2.529165842821106e-07, 1314.038016684814},
    {-45, 650, 3.10926530309972e-13, 2.377944567349247e-07, 1300.39108356372},
    {-40, 650, 2.944456739801343e-13, 2.243230792807459e-07, 1287.624323402257},
    {-35, 650, 2.798151792172417e-13, 2.12459337869421e-07, 1275.827210929307},
    {-30, 650, 2.670009049582385e-13, 2.021431577955934e-07, 1265.073650777293},
    {-25, 650, 2.55953589945515e-13, 1.933058193555435e-07, 1255.42073637324},
    {-20, 650, 2.466076112804135e-13, 1.858700487348538e-07, 1246.907642432214},
    {-15, 650, 2.388892520783613e-13, 1.797561344422846e-07, 1239.554577555656},
    {-10, 650, 2.327139037115113e-13, 1.748802448565601e-07, 1233.361804558381},
    {-5, 650, 2.279916868295324e-13, 1.711580628460141e-07, 1228.308601132025},
    {0, 650, 2.246222482584653e-13, 1.685009324271746e-07, 1224.352066330117},
    {5, 650, 2.224970011030102e-13, 1.668166699930651e-07, 1221.425447239037},
    {10, 650, 2.214901130976494e-13, 1.660026247147892e-07, 1219.43543998229},
    {15, 650, 2.214545900132604e-13, 1.659416220095262e-07, 1218.256927003531},
    {20, 650, 2.222007365476129e-13, 1.664852231257321e-07, 1217.72016696432},
    {25, 650, 2.234474497697024e-13, 1.674147998751998e-07, 1217.564656105342},
    {30, 650, 2.251209260287649e-13, 1.686735093793528e-07, 1217.731014010533},
    {35, 650, 2.274998058353219e-13, 1.70478536208496e-07, 1218.494698045831},
    {40, 650, 2.307674698711875e-13, 1.72974462803278e-07, 1220.042208755886},
    {45, 650, 2.350599886851693e-13, 1.76270584173973e-07, 1222.509666623582},
    {50, 650, 2.404819998970499e-13, 1.804543457464988e-07, 1225.999382849229},
    {55, 650, 2.471201695399277e-13, 1.856017737173328e-07, 1230.586090703878},
    {60, 650, 2.550439987501015e-13, 1.917790817912914e-07, 1236.320030483538},
    {65, 650, 2.643138294920875e-13, 1.990486715459252e-07, 1243.228741714577},
    {70, 650, 2.749784516401654e-13, 2.07468020763635e-07, 1251.318329084268},
    {75, 650, 2.870812395286228e-13, 2.170939151793471e-07, 1260.574481021827},
    {80, 650, 3.0065566314489e-13, 2.27979342246975e-07, 1270.963454939832},
    {85, 650, 3.157299428780493e-13, 2.401761301980843e-07, 1282.433069464936},
    {90, 650, 3.323202644034574e-13, 2.537295739483879e-07, 1294.913802828757},
}};
// MET.md §9.2 (e) RUN_T03_GRAM_MET: 5 columns as printed
constexpr std::array<std::array<double, 5>, 38> kRunT03GramMet{{
    {110, 650, 3.300833168859485e-13, 2.522819980672169e-07, 1298.294289826159},
    {-180, 650, 4.88761694259407e-13, 3.876161018155378e-07, 1401.642221711113},
    {-170, 650, 4.917508266864584e-13, 3.902532498981882e-07, 1403.368947267083},
    {-160, 650, 4.875186859260899e-13, 3.865203277494126e-07, 1400.922137633009},
    {-150, 650, 4.767717312978616e-13, 3.770683872005959e-07, 1394.648359145691},
    {-140, 650, 4.606574281981565e-13, 3.629711296458387e-07, 1385.076090251986},
    {-130, 650, 4.40577554501518e-13, 3.455328044042716e-07, 1372.851508481359},
    {-120, 650, 4.179920692062869e-13, 3.260927080440762e-07, 1358.677508137199},
    {-110, 650, 3.942760159235486e-13, 3.058831855195163e-07, 1343.262093705965},
    {-100, 650, 3.706123602639392e-13, 2.859329236386415e-07, 1327.279285087565},
    {-90, 650, 3.479505086082038e-13, 2.670344818988801e-07, 1311.342750497748},
    {-80, 650, 3.269922689706499e-13, 2.497433352517231e-07, 1295.990431192366},
    {-70, 650, 3.082186770868984e-13, 2.344115608854157e-07, 1281.677081361354},
    {-60, 650, 2.919182755749539e-13, 2.212237144494892e-07, 1268.771328549338},
    {-50, 650, 2.782300991719783e-13, 2.102407703918261e-07, 1257.553958899693},
    {-40, 650, 2.671704130140012e-13, 2.014294633916125e-07, 1248.214928797239},
    {-30, 650, 2.586605869470517e-13, 1.946884108455814e-07, 1240.847531990776},
    {-20, 650, 2.525330497988557e-13, 1.898558135077116e-07, 1235.439526132537},
    {-10, 650, 2.485357671263074e-13, 1.867129290597417e-07, 1231.86233872915},
    {0, 650, 2.463181137075919e-13, 1.849726785172083e-07, 1229.861005067986},
    {10, 650, 2.454222730966631e-13, 1.842703154924193e-07, 1229.048650738397},
    {20, 650, 2.452695147466733e-13, 1.84150630498333e-07, 1228.910228129672},
    {30, 650, 2.453689037928411e-13, 1.842284870451894e-07, 1229.000205913679},
    {40, 650, 2.461878514893182e-13, 1.848705304722484e-07, 1229.743047261012},
    {50, 650, 2.48534723597343e-13, 1.867121095971437e-07, 1231.861399775178},
    {60, 650, 2.531967628456345e-13, 1.903784000865842e-07, 1236.02965845925},
    {70, 650, 2.608906233022439e-13, 1.964516202598335e-07, 1242.793965229798},
    {80, 650, 2.721987338732682e-13, 2.054285571371229e-07, 1252.493025666606},
    {90, 650, 2.875032338967808e-13, 2.17671957342543e-07, 1265.192546686964},
    {100, 650, 3.068947339860902e-13, 2.333361169285967e-07, 1280.646367333047},
    {110, 650, 3.300833168859485e-13, 2.522819980672169e-07, 1298.294289826159},
    {120, 650, 3.563143597270511e-13, 2.739853549606858e-07, 1317.300973425763},
    {130, 650, 3.843468873948002e-13, 2.97485670095279e-07, 1336.632753291847},
    {140, 650, 4.125060861815031e-13, 3.213990845876497e-07, 1355.162055990796},
    {150, 650, 4.388499633791864e-13, 3.440392367755091e-07, 1371.783652522121},
    {160, 650, 4.614056661653197e-13, 3.63623699984735e-07, 1385.525130730158},
    {170, 650, 4.784532725972984e-13, 3.78544662979037e-07, 1395.63566277128},
    {180, 650, 4.887616941513287e-13, 3.876161017202384e-07, 1401.642221648552},
}};
}  // namespace

// ---------------------------------------------------------------------------
// MET.md §9.1: the TM02 §4.3 sample output, every printed digit.
TEST(Met, Tm02SampleOutput) {
  const MetState s = met2(tm02_sample());
  EXPECT_PRINTED(s.exospheric_temperature_K, 1031.207);
  // TM02 prints T = 1019.849; §4 gives 1019.849919 (MET.md §9.1 lists 1019.8499).
  // Rounded that prints 1019.850: the published digit is truncated or carries
  // the REAL*4 round-off of the 2002 program (9e-7 relative, ~15 float ulp).
  // The check is therefore one unit of the last printed digit, not a half.
  EXPECT_NEAR(s.temperature_K, 1019.849, 1e-3);
  EXPECT_PRINTED(s.number_density_m3[kMetN2], 0.3289E+14);
  EXPECT_PRINTED(s.number_density_m3[kMetO2], 0.1660E+13);
  EXPECT_PRINTED(s.number_density_m3[kMetO], 0.2811E+15);
  EXPECT_PRINTED(s.number_density_m3[kMetAr], 0.5398E+10);
  EXPECT_PRINTED(s.number_density_m3[kMetHe], 0.5449E+13);
  EXPECT_PRINTED(s.number_density_m3[kMetH], 0.1000E+07);
  EXPECT_PRINTED(s.mean_molecular_weight, 17.110);
  EXPECT_PRINTED(s.density_kg_m3, 0.9123E-11);
  EXPECT_PRINTED(s.log10_density, -11.040);
  EXPECT_PRINTED(s.pressure_Pa, 0.4521E-05);
  EXPECT_PRINTED(s.gravity_m_s2, 8.80982);
  EXPECT_PRINTED(s.specific_heat_ratio, 1.64095);
  EXPECT_PRINTED(s.pressure_scale_height_m, 56254.6);
  EXPECT_PRINTED(s.cp_J_kgK, 1244.11);
  EXPECT_PRINTED(s.cv_J_kgK, 758.168);
}

// The intermediate values MET.md §9.1 computed for the sample.
TEST(Met, Tm02SampleIntermediates) {
  MetTrace tr{};
  const MetState s = met2(tm02_sample(), &tr);
  EXPECT_PRINTED(s.solar_declination_rad / kDeg, -20.03164743);
  EXPECT_PRINTED(s.solar_hour_angle_rad / kDeg, -15.04512131);
  EXPECT_PRINTED(tr.tau, -0.8592685635);
  EXPECT_PRINTED(tr.theta, 0.2178899806);
  EXPECT_PRINTED(tr.eta, 0.5675081828);
  EXPECT_PRINTED(tr.t_c, 863.400000);
  EXPECT_PRINTED(tr.t_l, 996.161440);
  EXPECT_PRINTED(tr.delta_t_g, 60.324774);
  EXPECT_PRINTED(tr.tau_s, 0.0251117645);
  EXPECT_PRINTED(tr.delta_t_s, -25.279082);
  EXPECT_PRINTED(s.exospheric_temperature_K, 1031.207133);
  EXPECT_PRINTED(tr.t_x, 425.550402);
  EXPECT_PRINTED(tr.t_105, 218.458222);
  EXPECT_PRINTED(tr.integral_barometric, 20.998835022);
  EXPECT_PRINTED(tr.density_105_kg_m3, 2.226452078e-7);
  EXPECT_PRINTED(tr.integral_diffusion, 2.987854035);
  EXPECT_PRINTED(s.temperature_K, 1019.849919);
  EXPECT_PRINTED(s.number_density_m3[kMetN2], 3.289342e13);
  EXPECT_PRINTED(s.number_density_m3[kMetO2], 1.659572e12);
  EXPECT_PRINTED(s.number_density_m3[kMetO], 2.811225e14);
  EXPECT_PRINTED(s.number_density_m3[kMetAr], 5.398416e9);
  EXPECT_PRINTED(s.number_density_m3[kMetHe], 5.448579e12);
  EXPECT_PRINTED(s.density_kg_m3, 9.122976728e-12);
  EXPECT_PRINTED(s.mean_molecular_weight, 17.10953613);
}

// MET.md §9.1 "discriminating power": the sample rejects the MET-88 Sun and
// the 0-based day count.
TEST(Met, Tm02SampleDiscriminates) {
  MetInputs in = tm02_sample();
  in.variant = MetVariant::Jeod;  // MET-88 Sun (other JEOD details are < 1e-7 here)
  MetState s = met2(in);
  EXPECT_PRINTED(s.exospheric_temperature_K, 1031.231);
  EXPECT_PRINTED(s.density_kg_m3, 9.1237e-12);
  // d = 19 with everything else (the Sun of 1969-01-20 19:11) unchanged.
  in = tm02_sample();
  in.sun_source = MetSunSource::EcefVector;
  in.sun_direction_ecef = sun_ecef_of(met2(tm02_sample()), in.longitude_rad);
  in.day_of_year = 19;
  s = met2(in);
  EXPECT_PRINTED(s.exospheric_temperature_K, 1030.909);
  EXPECT_PRINTED(s.density_kg_m3, 9.1144e-12);
}

// ---------------------------------------------------------------------------
// MET.md §9.2 (a): JEOD RUN_T01_MET_VER, 120-140 km (lower-thermosphere term active).
TEST(Met, JeodRunT01MetVer) {
  MetInputs in = jeod_t01();
  double worst = 0.0;
  for (const auto& r : kRunT01MetVer) {
    in.altitude_m = r[0] * 1e3;
    const MetState s = met2(in);
    const double ours[11] = {s.exospheric_temperature_K, s.temperature_K, s.density_kg_m3, s.pressure_Pa,
                             s.mean_molecular_weight, s.number_density_m3[kMetN2], s.number_density_m3[kMetO2],
                             s.number_density_m3[kMetO], s.number_density_m3[kMetAr], s.number_density_m3[kMetHe],
                             s.number_density_m3[kMetH]};
    for (int k = 0; k < 11; ++k) {
      expect_rel(ours[k], r[k + 1], kJeodRelTol, "z = " + std::to_string(r[0]) + " column " + std::to_string(k + 1));
      worst = std::max(worst, std::fabs(ours[k] / r[k + 1] - 1.0));
    }
  }
  RecordProperty("worst_relative_error", std::to_string(worst));
}

// MET.md §9.2 (b): JEOD RUN_T02_MET_VER, 100-1000 km (boundary, diffusion,
// hydrogen, He correction, fairing).
TEST(Met, JeodRunT02MetVer) {
  MetInputs in = jeod_t02();
  double worst = 0.0;
  for (const auto& r : kRunT02MetVer) {
    in.altitude_m = r[0] * 1e3;
    const MetState s = met2(in);
    expect_rel(s.exospheric_temperature_K, 1231.724662723262, kJeodRelTol, "T_inf");
    const double ours[10] = {s.temperature_K, s.density_kg_m3, s.pressure_Pa, s.mean_molecular_weight,
                             s.number_density_m3[kMetN2], s.number_density_m3[kMetO2], s.number_density_m3[kMetO],
                             s.number_density_m3[kMetAr], s.number_density_m3[kMetHe], s.number_density_m3[kMetH]};
    for (int k = 0; k < 10; ++k) {
      expect_rel(ours[k], r[k + 1], kJeodRelTol, "z = " + std::to_string(r[0]) + " column " + std::to_string(k + 1));
      worst = std::max(worst, std::fabs(ours[k] / r[k + 1] - 1.0));
    }
  }
  RecordProperty("worst_relative_error", std::to_string(worst));
}

// MET.md §9.2 (c): JEOD RUN_T01_GRAM_MET, the fairing row and 1050-1500 km.
TEST(Met, JeodRunT01GramMet) {
  MetInputs in = jeod_t02();
  for (const auto& r : kRunT01GramMet) {
    in.altitude_m = r[0] * 1e3;
    const MetState s = met2(in);
    expect_rel(s.density_kg_m3, r[1], kJeodRelTol, "rho at z = " + std::to_string(r[0]));
    expect_rel(s.pressure_Pa, r[2], kJeodRelTol, "p at z = " + std::to_string(r[0]));
    expect_rel(s.temperature_K, r[3], kJeodRelTol, "T at z = " + std::to_string(r[0]));
  }
}

// MET.md §9.2 (d), (e): latitude and longitude sweeps at 650 km. The run input
// alternates the altitude between 649.9999 km (first row, then every second)
// and 650 km; the table prints 650 throughout.
TEST(Met, JeodLatitudeAndLongitudeSweeps) {
  MetInputs in = jeod_t02();
  for (std::size_t i = 0; i < kRunT02GramMet.size(); ++i) {
    const auto& r = kRunT02GramMet[i];
    in.geodetic_latitude_rad = r[0] * kDeg;
    in.altitude_m = i % 2 == 0 ? 649.9999e3 : 650e3;
    const MetState s = met2(in);
    const std::string w = "lat " + std::to_string(r[0]);
    expect_rel(s.density_kg_m3, r[2], kJeodRelTol, w + " rho");
    expect_rel(s.pressure_Pa, r[3], kJeodRelTol, w + " p");
    expect_rel(s.temperature_K, r[4], kJeodRelTol, w + " T");
  }
  in = jeod_t02();
  for (std::size_t i = 0; i < kRunT03GramMet.size(); ++i) {
    const auto& r = kRunT03GramMet[i];
    in.longitude_rad = r[0] * kDeg;
    in.altitude_m = i % 2 == 0 ? 649.9999e3 : 650e3;
    const MetState s = met2(in);
    const std::string w = "lon " + std::to_string(r[0]);
    expect_rel(s.density_kg_m3, r[2], kJeodRelTol, w + " rho");
    expect_rel(s.pressure_Pa, r[3], kJeodRelTol, w + " p");
    expect_rel(s.temperature_K, r[4], kJeodRelTol, w + " T");
  }
}

// ---------------------------------------------------------------------------
// MET.md §9.3: Eagle's "J70 with MET modifications" demo. MET.md evaluates §4
// with the V2.0 Sun of 1979-06-03 00:00 and Eagle's 0-based day count d = 153
// (1979-06-03 is day 154). We reproduce that with the Sun of day 154 passed as
// an ECEF vector and day_of_year = 153, and compare with Eagle's own output to
// the size of its different Sun (1.4e-7 in T_inf, 4.4e-7 in rho).
TEST(Met, EagleDemo) {
  MetInputs in;
  in.variant = MetVariant::V2_0;
  in.year = 1979;
  in.day_of_year = 153;
  in.utc_seconds = 0.0;
  in.altitude_m = 303.04166e3;
  in.geodetic_latitude_rad = -21.0 * kDeg;
  in.longitude_rad = 36.0 * kDeg;
  in.f107_sfu = 60.07;
  in.f107_average_sfu = 109.56;
  in.ap = 9.3;
  in.day_of_year = 154;
  const std::array<double, 3> sun = sun_ecef_of(met2(in), in.longitude_rad);
  in.sun_source = MetSunSource::EcefVector;
  in.sun_direction_ecef = sun;
  in.day_of_year = 153;
  MetState s = met2(in);
  EXPECT_PRINTED(s.exospheric_temperature_K, 698.9463);
  EXPECT_PRINTED(s.temperature_K, 690.8523);
  EXPECT_PRINTED(s.density_kg_m3, 6.47341137e-12);
  EXPECT_PRINTED(s.pressure_Pa, 2.24837071e-06);
  EXPECT_PRINTED(s.mean_molecular_weight, 16.5377808);
  // Eagle's printed values, to within its Sun's difference (2e-7 T, 1e-6 rho/p).
  expect_rel(s.exospheric_temperature_K, 698.9464, 2e-7, "Eagle T_inf");
  expect_rel(s.temperature_K, 690.8524, 2e-7, "Eagle T");
  expect_rel(s.density_kg_m3, 6.47341420e-12, 1e-6, "Eagle rho");
  expect_rel(s.pressure_Pa, 2.24837188e-06, 1e-6, "Eagle p");
  expect_rel(s.mean_molecular_weight, 16.5377812, 1e-7, "Eagle M");
  // With the MET convention d = 154 (and its own Sun).
  in.sun_source = MetSunSource::FromTime;
  in.day_of_year = met_utc_from_calendar(1979, 6, 3, 0, 0, 0.0).day_of_year;
  ASSERT_EQ(in.day_of_year, 154);
  s = met2(in);
  EXPECT_PRINTED(s.exospheric_temperature_K, 698.052);
  EXPECT_PRINTED(s.density_kg_m3, 6.44043e-12);
}

// ---------------------------------------------------------------------------
// MET.md §9.4: NESC epoch 2007-11-20 00:00 UTC (derived values, not published).
namespace {
struct NescRow {
  double lat_deg, lon_deg, alt_km, f107, ap;
  const char *t_inf, *t, *rho, *mbar, *p, *rho_v20;
};
constexpr NescRow kNesc[] = {
    {49.581946, 108.939905, 434.991316, 70, 0, "670.6127", "669.2048", "1.90038e-13", "12.75417", "8.29038e-08", "1.90076e-13"},
    {49.581946, 108.939905, 434.991316, 128.8, 15.7, "981.7630", "978.0265", "1.61567e-12", "15.67237", "8.38292e-07", "1.61587e-12"},
    {49.581946, 108.939905, 434.991316, 250, 25, "1467.5771", "1457.4601", "7.22409e-12", "17.18374", "5.09435e-06", "7.22466e-12"},
    {49.582911, 108.939905, 398.254539, 70, 0, "670.6128", "668.5139", "4.57653e-13", "14.19246", "1.79232e-07", "4.57736e-13"},
    {49.582911, 108.939905, 398.254539, 128.8, 15.7, "981.7630", "976.1928", "3.11207e-12", "16.17738", "1.56136e-06", "3.11241e-12"},
    {49.582911, 108.939905, 398.254539, 250, 25, "1467.5772", "1452.4958", "1.18010e-11", "17.70752", "8.04827e-06", "1.18018e-11"},
    {0, 0, 400, 70, 0, "649.1045", "647.2146", "3.58430e-13", "13.82303", "1.39533e-07", "3.58399e-13"},
    {0, 0, 400, 128.8, 15.7, "953.4320", "948.3605", "2.66746e-12", "16.04425", "1.31093e-06", "2.66732e-12"},
    {0, 0, 400, 250, 25, "1425.1828", "1411.4146", "1.06476e-11", "17.56254", "7.11454e-06", "1.06473e-11"},
};
void expect_printed_str(double actual, const char* printed, const std::string& what) {
  EXPECT_NEAR(actual, std::strtod(printed, nullptr), half_unit_of_print(printed) * (1 + 1e-9))
      << what << " printed " << printed;
}
MetInputs nesc(const NescRow& r, MetVariant v) {
  MetInputs in;
  in.variant = v;
  const MetUtc u = met_utc_from_julian_date(2454424.5);
  in.year = u.year;
  in.day_of_year = u.day_of_year;
  in.utc_seconds = u.utc_seconds;
  in.geodetic_latitude_rad = r.lat_deg * kDeg;
  in.longitude_rad = r.lon_deg * kDeg;
  in.altitude_m = r.alt_km * 1e3;
  in.f107_sfu = in.f107_average_sfu = r.f107;
  in.ap = r.ap;
  return in;
}
}  // namespace

TEST(Met, NescEpochValues) {
  for (const NescRow& r : kNesc) {
    const std::string w = "lat " + std::to_string(r.lat_deg) + " alt " + std::to_string(r.alt_km) + " F " +
                          std::to_string(r.f107);
    const MetState s = met2(nesc(r, MetVariant::Jeod));
    expect_printed_str(s.exospheric_temperature_K, r.t_inf, w + " T_inf");
    expect_printed_str(s.temperature_K, r.t, w + " T");
    expect_printed_str(s.density_kg_m3, r.rho, w + " rho");
    expect_printed_str(s.mean_molecular_weight, r.mbar, w + " M");
    expect_printed_str(s.pressure_Pa, r.p, w + " p");
    const MetState v = met2(nesc(r, MetVariant::V2_0));
    expect_printed_str(v.density_kg_m3, r.rho_v20, w + " rho V2.0 Sun");
  }
  // V2.0-Sun T_inf for the elliptic rows.
  EXPECT_PRINTED(met2(nesc(kNesc[0], MetVariant::V2_0)).exospheric_temperature_K, 670.6327);
  EXPECT_PRINTED(met2(nesc(kNesc[1], MetVariant::V2_0)).exospheric_temperature_K, 981.7892);
  EXPECT_PRINTED(met2(nesc(kNesc[2], MetVariant::V2_0)).exospheric_temperature_K, 1467.6164);
}

namespace {
struct Geo {
  double lat, lon, h;
};
// WGS-84 geodetic coordinates of an ECEF point (fixed-point iteration on the
// latitude, converged to round-off for LEO points).
Geo geodetic_wgs84(double x, double y, double z) {
  const double a = 6378137.0, f = 1.0 / 298.257223563, e2 = f * (2.0 - f);
  const double p = std::hypot(x, y);
  double lat = std::atan2(z, p * (1.0 - e2)), h = 0.0;
  for (int i = 0; i < 30; ++i) {
    const double sl = std::sin(lat);
    const double N = a / std::sqrt(1.0 - e2 * sl * sl);
    h = p / std::cos(lat) - N;
    lat = std::atan2(z, p * (1.0 - e2 * N / (N + h)));
  }
  return {lat, std::atan2(y, x), h};
}
}  // namespace

TEST(Met, NescEpochSunAndIntermediates) {
  // Sun at the epoch; with longitude 0 the local hour angle is the Greenwich one.
  NescRow g = kNesc[6];
  MetState s = met2(nesc(g, MetVariant::Jeod));
  EXPECT_PRINTED(s.solar_declination_rad / kDeg, -19.55296031);
  EXPECT_PRINTED(s.solar_hour_angle_rad / kDeg, -176.37517682);
  s = met2(nesc(g, MetVariant::V2_0));
  EXPECT_PRINTED(s.solar_declination_rad / kDeg, -19.54854664);
  EXPECT_PRINTED(s.solar_hour_angle_rad / kDeg, -176.35703187);

  // Elliptic t0, JEOD options, all three levels.
  struct Level {
    const char *t_c, *t_l, *dt_g, *dt_s, *t_inf, *t_x, *t105, *i_b, *rho105, *i_d, *t, *n2, *o2, *o, *ar, *he, *rho, *m;
  };
  const Level lv[3] = {
      {"615.400000", "645.318749", "0", "25.293985", "670.612734", "366.576461", "209.836876", "21.247507126",
       "2.249627781e-07", "5.150574140", "669.204840", "3.330131e+10", "5.958311e+08", "6.478182e+12",
       "2.451277e+05", "2.461594e+12", "1.900380705e-13", "12.75417000"},
      {"810.616000", "850.025516", "87.220909", "44.516533", "981.762958", "419.534747", "217.578800",
       "21.023669454", "2.228783859e-07", "3.842774633", "978.026515", "1.918761e+12", "6.425907e+10",
       "5.640389e+13", "9.230636e+07", "3.699860e+12", "1.615669594e-12", "15.67237156"},
      {"1213.000000", "1271.972119", "111.466472", "84.138519", "1467.577110", "462.282551", "223.828063",
       "20.849693618", "2.212368871e-07", "2.939750894", "1457.460140", "2.755666e+13", "1.422747e+12",
       "2.196981e+14", "4.845969e+09", "4.508019e+12", "7.224087994e-12", "17.18373839"},
  };
  // The intermediates carry up to 10 digits, more than the inputs MET.md
  // prints determine: the geodetic coordinates come from an ECEF position
  // printed to 1 mm (and the 6-decimal table coordinates are coarser still).
  // So each value is evaluated at the geodetic point of the printed ECEF
  // position, and its tolerance is half a unit of the printed digit plus the
  // largest change over the corners of the +-0.5 mm box around that position.
  constexpr double kX = -1436381.465, kY = 4185811.710, kZ = 5163944.672;
  constexpr int kQ = 22;
  const auto eval = [](int level, double x, double y, double z) {
    const Geo geo = geodetic_wgs84(x, y, z);
    MetInputs in = nesc(kNesc[level], MetVariant::Jeod);
    in.geodetic_latitude_rad = geo.lat;
    in.longitude_rad = geo.lon;
    in.altitude_m = geo.h;
    MetTrace tr{};
    const MetState e = met2(in, &tr);
    return std::array<double, kQ>{tr.tau, tr.theta, tr.eta, tr.tau_s, tr.t_c, tr.t_l, tr.delta_t_g, tr.delta_t_s,
                                  e.exospheric_temperature_K, tr.t_x, tr.t_105, tr.integral_barometric,
                                  tr.density_105_kg_m3, tr.integral_diffusion, e.temperature_K,
                                  e.number_density_m3[kMetN2], e.number_density_m3[kMetO2], e.number_density_m3[kMetO],
                                  e.number_density_m3[kMetAr], e.number_density_m3[kMetHe], e.density_kg_m3,
                                  e.mean_molecular_weight};
  };
  const char* names[kQ] = {"tau", "theta", "eta", "tau_s", "T_c", "T_l", "dT_g", "dT_s", "T_inf", "T_x", "T105",
                           "I_b", "rho105", "I_d", "T", "N2", "O2", "O", "Ar", "He", "rho", "M"};
  for (int k = 0; k < 3; ++k) {
    const Level& L = lv[k];
    const char* printed[kQ] = {"-1.8660582432", "0.2620523355", "0.6033158715", "0.8302503815", L.t_c, L.t_l,
                               L.dt_g, L.dt_s, L.t_inf, L.t_x, L.t105, L.i_b, L.rho105, L.i_d, L.t, L.n2, L.o2,
                               L.o, L.ar, L.he, L.rho, L.m};
    const auto centre = eval(k, kX, kY, kZ);
    std::array<double, kQ> spread{};
    for (int c = 0; c < 8; ++c) {
      const auto q = eval(k, kX + ((c & 1) ? 5e-4 : -5e-4), kY + ((c & 2) ? 5e-4 : -5e-4), kZ + ((c & 4) ? 5e-4 : -5e-4));
      for (int i = 0; i < kQ; ++i) spread[i] = std::max(spread[i], std::fabs(q[i] - centre[i]));
    }
    for (int i = 0; i < kQ; ++i) {
      const double tol = half_unit_of_print(printed[i]) * (1 + 1e-9) + spread[i];
      EXPECT_NEAR(centre[i], std::strtod(printed[i], nullptr), tol)
          << "level " << k << " " << names[i] << " printed " << printed[i];
    }
    MetInputs in = nesc(kNesc[k], MetVariant::Jeod);
    EXPECT_EQ(met2(in).number_density_m3[kMetH], 1.0) << "JEOD H placeholder";
  }
}

// ---------------------------------------------------------------------------
// Time helpers: MET.md §4.1 checks.
TEST(Met, CalendarHelpers) {
  MetUtc u = met_utc_from_julian_date(2440241.5);
  EXPECT_EQ(u.year, 1969);
  EXPECT_EQ(u.day_of_year, 20);
  EXPECT_EQ(u.utc_seconds, 0.0);
  u = met_utc_from_julian_date(2451544.5);
  EXPECT_EQ(u.year, 2000);
  EXPECT_EQ(u.day_of_year, 1);
  u = met_utc_from_julian_date(2454424.5, 28800.0 / 86400.0);
  EXPECT_EQ(u.year, 2007);
  EXPECT_EQ(u.day_of_year, 324);
  EXPECT_NEAR(u.utc_seconds, 28800.0, 1e-9);
  u = met_utc_from_julian_date(2454424.0, 0.5 + 69060.0 / 86400.0);  // other split
  EXPECT_EQ(u.day_of_year, 324);
  EXPECT_NEAR(u.utc_seconds, 69060.0, 1e-9);
  u = met_utc_from_julian_date(2451910.5 - 1.0);  // 2000-12-31, leap year
  EXPECT_EQ(u.year, 2000);
  EXPECT_EQ(u.day_of_year, 366);
  EXPECT_EQ(met_utc_from_calendar(2007, 11, 20, 0, 0, 0.0).day_of_year, 324);
  EXPECT_EQ(met_utc_from_calendar(2100, 3, 1, 0, 0, 0.0).day_of_year, 60);  // 2100 is not a leap year
}

// ---------------------------------------------------------------------------
// Range errors name the input and its range.
TEST(Met, RangeErrors) {
  const auto throws_naming = [](MetInputs in, const std::string& name) {
    try {
      met2(in);
      ADD_FAILURE() << "no throw for " << name;
    } catch (const MetRangeError& e) {
      EXPECT_NE(std::string(e.what()).find(name), std::string::npos) << e.what();
    }
  };
  MetInputs in = tm02_sample();
  EXPECT_NO_THROW(met2(in));
  in.altitude_m = 90e3;
  EXPECT_NO_THROW(met2(in));
  in.altitude_m = 2500e3;
  EXPECT_NO_THROW(met2(in));
  in.altitude_m = 89.999e3;
  throws_naming(in, "altitude_m");
  in.altitude_m = 2500.001e3;
  throws_naming(in, "altitude_m");
  in.altitude_m = std::numeric_limits<double>::quiet_NaN();
  throws_naming(in, "altitude_m");
  in = tm02_sample();
  in.geodetic_latitude_rad = 1.6;
  throws_naming(in, "geodetic_latitude_rad");
  in = tm02_sample();
  in.longitude_rad = std::numeric_limits<double>::infinity();
  throws_naming(in, "longitude_rad");
  in = tm02_sample();
  in.f107_sfu = 401.0;
  throws_naming(in, "f107_sfu");
  in = tm02_sample();
  in.f107_average_sfu = -1.0;
  throws_naming(in, "f107_average_sfu");
  in = tm02_sample();
  in.ap = std::numeric_limits<double>::quiet_NaN();
  throws_naming(in, "ap");
  in = tm02_sample();
  in.geomagnetic_index = MetGeomagneticIndex::Kp;
  in.kp = 9.5;
  throws_naming(in, "kp");
  in = tm02_sample();
  in.day_of_year = 366;  // 1969 is not a leap year
  throws_naming(in, "day_of_year");
  in = tm02_sample();
  in.year = 2051;
  throws_naming(in, "year");
  in = tm02_sample();
  in.utc_seconds = -1.0;
  throws_naming(in, "utc_seconds");
  in = tm02_sample();
  in.sun_source = MetSunSource::EcefVector;
  in.sun_direction_ecef = {0.0, 0.0, 0.0};
  throws_naming(in, "sun_direction_ecef");
}

// ---------------------------------------------------------------------------
// Physical and structural checks.

// An external ECEF Sun vector built from MET's own declination and hour angle
// gives the same atmosphere (§4.2.3).
TEST(Met, EcefSunVectorMatchesInternalSun) {
  for (MetVariant v : {MetVariant::V2_0, MetVariant::Jeod}) {
    MetInputs in = tm02_sample();
    in.variant = v;
    const MetState a = met2(in);
    const double subsolar_lon = in.longitude_rad - a.solar_hour_angle_rad;
    in.sun_source = MetSunSource::EcefVector;
    const double c = std::cos(a.solar_declination_rad);
    in.sun_direction_ecef = {3.0 * c * std::cos(subsolar_lon), 3.0 * c * std::sin(subsolar_lon),
                             3.0 * std::sin(a.solar_declination_rad)};
    const MetState b = met2(in);
    EXPECT_NEAR(b.solar_declination_rad, a.solar_declination_rad, 1e-14);
    EXPECT_NEAR(b.solar_hour_angle_rad, a.solar_hour_angle_rad, 1e-13);
    EXPECT_NEAR(b.density_kg_m3 / a.density_kg_m3, 1.0, 1e-12);
  }
}

// Temperature-profile identities of §4.4 and the hydrostatic bookkeeping.
TEST(Met, TemperatureProfileIdentities) {
  MetInputs in = tm02_sample();
  MetTrace tr{};
  in.altitude_m = 90e3;
  MetState s = met2(in, &tr);
  EXPECT_NEAR(s.temperature_K, 183.0, 1e-12);
  EXPECT_NEAR(s.mean_molecular_weight, 28.878082, 5e-7);  // M(90), §4.6
  // rho(90) = 2.1926e-5 * M90 / T90 (no integral), before the §4.13 term (S(90) = 0).
  EXPECT_NEAR(s.density_kg_m3 / (2.1926e-5 * 28.87808225 / 183.0), 1.0, 1e-8);
  in.altitude_m = 125e3;
  s = met2(in, &tr);
  EXPECT_NEAR(s.temperature_K, tr.t_x, 1e-9);
  in.altitude_m = 100e3;
  EXPECT_NEAR(met2(in).mean_molecular_weight, 28.15204, 1e-12);
  in.altitude_m = 2500e3;
  s = met2(in);
  EXPECT_GT(s.temperature_K, s.exospheric_temperature_K - 0.1);
  EXPECT_LE(s.temperature_K, s.exospheric_temperature_K);
}

// Density falls with altitude everywhere in 90-2500 km (across 105, 125, 170,
// 440, 500 km and every quadrature cell edge) for a range of conditions.
TEST(Met, DensityDecreasesWithAltitude) {
  for (MetVariant v : {MetVariant::V2_0, MetVariant::Jeod})
    for (double f : {70.0, 128.8, 250.0})
      for (double lat : {-80.0, 0.0, 55.0}) {
        MetInputs in = tm02_sample();
        in.variant = v;
        in.f107_sfu = in.f107_average_sfu = f;
        in.geodetic_latitude_rad = lat * kDeg;
        double prev = std::numeric_limits<double>::infinity();
        for (double z = 90.0; z <= 2500.0; z += 0.5) {
          in.altitude_m = z * 1e3;
          const MetState s = met2(in);
          ASSERT_LT(s.density_kg_m3, prev) << "z " << z << " F " << f << " lat " << lat;
          ASSERT_GT(s.pressure_Pa, 0.0);
          prev = s.density_kg_m3;
        }
      }
}

// No jumps where MET is smooth: the quadrature cell edges and the fairing
// (440 km start, smooth cos^2). MET itself has two small steps, checked for
// their known cause: at 105 km the §4.8 composition formulas do not sum
// exactly to the barometric density (a few 1e-6), and at 500 km hydrogen
// replaces its placeholder (MET.md §4.10).
TEST(Met, ContinuityAtRegimeBoundaries) {
  MetInputs in = tm02_sample();
  in.variant = MetVariant::Jeod;
  in.geodetic_latitude_rad = 70.0 * kDeg;  // strong He correction (winter north)
  in.year = 2007;
  in.day_of_year = 355;
  const double h = 1e-7;  // km; moves rho by < 1e-7 and T by < 1e-8 relative
  const auto pair = [&](double zb) {
    in.altitude_m = (zb - h) * 1e3;
    const MetState lo = met2(in);
    in.altitude_m = (zb + h) * 1e3;
    const MetState hi = met2(in);
    return std::pair{lo, hi};
  };
  for (double zb : {125.0, 160.0, 200.0, 300.0, 440.0, 499.99, 1500.0}) {
    const auto [lo, hi] = pair(zb);
    EXPECT_NEAR(hi.density_kg_m3 / lo.density_kg_m3, 1.0, 1e-7) << "z = " << zb;
    EXPECT_NEAR(hi.temperature_K / lo.temperature_K, 1.0, 5e-8) << "z = " << zb;
  }
  {
    const auto [lo, hi] = pair(105.0);
    EXPECT_NEAR(hi.density_kg_m3 / lo.density_kg_m3, 1.0, 1e-5);
    EXPECT_NEAR(hi.temperature_K / lo.temperature_K, 1.0, 5e-8);
  }
  {
    const auto [lo, hi] = pair(500.0);
    const double m_h = 1.00797e-3 / 6.02257e23;  // kg per H atom
    const double expected = (hi.number_density_m3[kMetH] - lo.number_density_m3[kMetH]) * m_h;
    EXPECT_GT(expected, 0.0);
    EXPECT_NEAR((hi.density_kg_m3 - lo.density_kg_m3) / lo.density_kg_m3, expected / lo.density_kg_m3, 1e-7);
  }
}

// Higher solar flux, higher density at 400 km (and higher T_inf).
TEST(Met, HigherF107HigherDensityAt400km) {
  MetInputs in = tm02_sample();
  in.altitude_m = 400e3;
  double prev_rho = 0.0, prev_t = 0.0;
  for (double f = 60.0; f <= 250.0; f += 10.0) {
    in.f107_sfu = in.f107_average_sfu = f;
    const MetState s = met2(in);
    EXPECT_GT(s.density_kg_m3, prev_rho) << "F " << f;
    EXPECT_GT(s.exospheric_temperature_K, prev_t) << "F " << f;
    prev_rho = s.density_kg_m3;
    prev_t = s.exospheric_temperature_K;
  }
  // And higher ap, higher density.
  in.f107_sfu = in.f107_average_sfu = 128.8;
  in.ap = 0.0;
  const double quiet = met2(in).density_kg_m3;
  in.ap = 50.0;
  EXPECT_GT(met2(in).density_kg_m3, 1.2 * quiet);
}

// The diurnal bulge: at fixed time and latitude = solar declination, density at
// 400 km peaks where tau = 0, i.e. H = 37 deg - 6 deg sin(H + 43 deg) ~ 31 deg,
// local solar time ~14 h (TM02 §3.2.2), and is lowest near 3 h.
TEST(Met, DiurnalBulgeNear14hLocalSolarTime) {
  MetInputs in = tm02_sample();
  in.altitude_m = 400e3;
  const MetState ref = met2(in);
  in.geodetic_latitude_rad = ref.solar_declination_rad;
  double best = -1.0, best_lst = 0.0, worst = 1e9, worst_lst = 0.0;
  for (double lon = -180.0; lon < 180.0; lon += 0.05) {
    in.longitude_rad = lon * kDeg;
    const MetState s = met2(in);
    double lst = 12.0 + s.solar_hour_angle_rad / kDeg / 15.0;
    if (lst < 0.0) lst += 24.0;
    if (s.density_kg_m3 > best) {
      best = s.density_kg_m3;
      best_lst = lst;
    }
    if (s.density_kg_m3 < worst) {
      worst = s.density_kg_m3;
      worst_lst = lst;
    }
  }
  // Analytic peak: solve H + beta + p sin(H + gamma) = 0.
  double H = 0.6;
  for (int i = 0; i < 50; ++i) H = 0.6457718 - 0.1047198 * std::sin(H + 0.7504916);
  const double lst_peak = 12.0 + H / kDeg / 15.0;
  EXPECT_NEAR(best_lst, lst_peak, 0.01);
  EXPECT_GT(best_lst, 13.8);
  EXPECT_LT(best_lst, 14.3);
  EXPECT_GT(worst_lst, 2.0);
  EXPECT_LT(worst_lst, 4.5);
  EXPECT_GT(best / worst, 1.5);  // a real day/night contrast at 400 km
}

// Semiannual variation (§4.3, eqs 23-24): an exospheric-temperature term that
// depends only on the day and F10.7-bar (not on latitude, F or ap), with the
// principal minimum in July, secondary minimum in January, principal maximum
// in October-November and secondary maximum in April.
TEST(Met, SemiannualVariation) {
  MetInputs in = tm02_sample();
  in.year = 2007;
  double dts[366];
  for (int d = 1; d <= 365; ++d) {
    in.day_of_year = d;
    MetTrace a{}, b{};
    met2(in, &a);
    MetInputs other = in;
    other.geodetic_latitude_rad = -60.0 * kDeg;
    other.f107_sfu = 80.0;
    other.ap = 40.0;
    met2(other, &b);
    EXPECT_EQ(a.delta_t_s, b.delta_t_s) << "day " << d;
    dts[d] = a.delta_t_s;
  }
  const auto argext = [&](int lo, int hi, bool max) {
    int k = lo;
    for (int d = lo; d <= hi; ++d)
      if (max ? dts[d] > dts[k] : dts[d] < dts[k]) k = d;
    return k;
  };
  const int min_all = argext(1, 365, false), max_all = argext(1, 365, true);
  EXPECT_GE(min_all, 182);  // July
  EXPECT_LE(min_all, 212);
  EXPECT_GE(max_all, 274);  // October-November
  EXPECT_LE(max_all, 334);
  const int min_jan = argext(1, 59, false), max_apr = argext(60, 150, true);
  EXPECT_LE(min_jan, 31);  // January minimum, shallower than July's
  EXPECT_GT(dts[min_jan], dts[min_all]);
  EXPECT_GE(max_apr, 91);  // April maximum, lower than October's
  EXPECT_LE(max_apr, 120);
  EXPECT_LT(dts[max_apr], dts[max_all]);
  // Amplitude scales with F10.7-bar: dT_s - 2.41 is proportional to it.
  in.day_of_year = max_all;
  in.f107_sfu = in.f107_average_sfu = 100.0;
  MetTrace a{}, b{};
  met2(in, &a);
  in.f107_average_sfu *= 2.0;
  met2(in, &b);
  EXPECT_NEAR(b.delta_t_s - 2.41, 2.0 * (a.delta_t_s - 2.41), 1e-9);
}

// Lower-thermosphere seasonal-latitudinal variation (§4.13): only the total
// density changes, by S(z) P sin^2(phi) sign(phi) in log10: largest near
// 110 km, zero above 170 km, higher in the winter hemisphere (northern in
// December/January, southern in June/July).
TEST(Met, LowerThermosphereSeasonalLatitudinal) {
  for (MetVariant v : {MetVariant::V2_0, MetVariant::Jeod}) {
    MetInputs in = tm02_sample();
    in.variant = v;
    in.year = 2007;
    const auto ratio = [&](int doy, double lat_deg, double z_km) {
      in.day_of_year = doy;
      in.geodetic_latitude_rad = lat_deg * kDeg;
      in.altitude_m = z_km * 1e3;
      MetTrace tr{};
      const MetState s = met2(in, &tr);
      // Density from the (unchanged) species versus the corrected total.
      double sm = 0.0;
      const double m[6] = {28.0134, 31.9988, 15.9994, 39.948, 4.0026, 1.00797};
      for (int i = 0; i < 6; ++i) sm += m[i] * s.number_density_m3[i];
      const double from_species = z_km <= 105.0 ? tr.density_105_kg_m3 : sm / 6.02257e23 * 1e-3;
      return s.density_kg_m3 / from_species;
    };
    EXPECT_GT(ratio(15, 60.0, 110.0), 1.01);   // northern winter: denser north
    EXPECT_LT(ratio(15, -60.0, 110.0), 0.99);  // ... thinner south
    EXPECT_LT(ratio(196, 60.0, 110.0), 0.99);  // northern summer: reversed
    EXPECT_GT(ratio(196, -60.0, 110.0), 1.01);
    EXPECT_NEAR(ratio(15, 0.0, 110.0), 1.0, 1e-15);
    EXPECT_NEAR(ratio(15, 60.0, 171.0), 1.0, 1e-12);
    EXPECT_NEAR(ratio(15, 60.0, 100.0), ratio(15, 60.0, 100.0), 0.0);
    // Largest near 110 km: compare with 100 and 140 km.
    const double r110 = std::log10(ratio(15, 60.0, 110.0));
    EXPECT_GT(r110, std::log10(ratio(15, 60.0, 100.0)));
    EXPECT_GT(r110, std::log10(ratio(15, 60.0, 140.0)));
  }
}

// Helium seasonal-latitudinal variation (§4.14): a winter-pole helium bulge
// above 500 km, faired in from 440 km; none at the equator or at equinox.
TEST(Met, HeliumWinterBulge) {
  MetInputs in = tm02_sample();
  in.variant = MetVariant::Jeod;
  in.year = 2007;
  in.day_of_year = 355;  // December solstice, Sun south
  in.altitude_m = 600e3;
  MetTrace tr{};
  in.geodetic_latitude_rad = 75.0 * kDeg;  // winter
  met2(in, &tr);
  EXPECT_GT(tr.log10_helium, 0.2);
  in.geodetic_latitude_rad = -75.0 * kDeg;  // summer
  met2(in, &tr);
  EXPECT_LT(tr.log10_helium, -0.1);
  in.geodetic_latitude_rad = 0.0;
  met2(in, &tr);
  EXPECT_NEAR(tr.log10_helium, 0.0, 2e-5);  // JEOD's 0.35355 for sin^3(pi/4)
  in.variant = MetVariant::V2_0;
  met2(in, &tr);
  EXPECT_NEAR(tr.log10_helium, 0.0, 1e-15);
  // June: reversed.
  in.day_of_year = 172;
  in.geodetic_latitude_rad = 75.0 * kDeg;
  met2(in, &tr);
  EXPECT_LT(tr.log10_helium, -0.1);
  // Fairing weight: 1 at 440, 1/2 at 470, 0 from 500 km.
  for (auto [z, c] : {std::pair{430.0, 1.0}, {470.0, 0.5}, {500.0, 0.0}, {700.0, 0.0}}) {
    in.altitude_m = z * 1e3;
    met2(in, &tr);
    EXPECT_NEAR(tr.fairing_weight, c, 1e-15) << z;
  }
}

// Pure function: same inputs, same bits, in any order.
TEST(Met, Deterministic) {
  const MetInputs in = tm02_sample();
  const MetState a = met2(in);
  MetInputs other = in;
  other.altitude_m = 1200e3;
  met2(other);
  const MetState b = met2(in);
  EXPECT_EQ(a.density_kg_m3, b.density_kg_m3);
  EXPECT_EQ(a.temperature_K, b.temperature_K);
}
