// SPDX-FileCopyrightText: 2026 MotionDex developers
// SPDX-License-Identifier: MIT

#include "feature_space.h"
#include "input_normalisation.h"
#include "motion_signature.h"
#include "psi_similarity.h"

#include <Eigen/SVD>
#include <QTest>

using namespace motiondex;

class tst_CoreSignature : public QObject
{
    Q_OBJECT

private slots:
    void defaultNormalisationFollowsTheKindOfData();
    void signatureMatchesJacobiSvd_data();
    void signatureMatchesJacobiSvd();
    void knownDecomposition();
    void rejectsDegenerateMatrices();
    void signatureFromGramMatchesFrames();
    void constantChannelIsFinite();
    void thinTakesAreDecomposedOnTheFramesSide_data();
    void thinTakesAreDecomposedOnTheFramesSide();
    void featureSignRule();
    void featureSpaceIsFixedUntilRebuild();
    void psiOfIdenticalTakesIsOne();
    void psiHandComputedPair();
    void psiIgnoresVectorSigns();
};

void tst_CoreSignature::signatureMatchesJacobiSvd_data()
{
    QTest::addColumn<int>("frames");
    QTest::addColumn<int>("attributes");
    QTest::newRow("glove-like 80x22") << 80 << 22;
    QTest::newRow("mocap-like 200x54") << 200 << 54;
    QTest::newRow("few frames 5x22") << 5 << 22;
}

void tst_CoreSignature::signatureMatchesJacobiSvd()
{
    QFETCH(int, frames);
    QFETCH(int, attributes);
    std::srand(unsigned(frames * 131 + attributes));
    const Eigen::MatrixXd m = Eigen::MatrixXd::Random(frames, attributes);
    const MotionSignature s = computeSignature(m);
    Eigen::JacobiSVD<Eigen::MatrixXd> svd(m, Eigen::ComputeFullV);
    const Eigen::Index rank = std::min(frames, attributes);
    for (Eigen::Index i = 0; i < rank; ++i)
        QVERIFY(std::abs(s.eigenvalues(i) - svd.singularValues()(i) * svd.singularValues()(i))
                < 1e-8 * s.eigenvalues(0));
    // u₁ is unique up to sign when σ₁ > σ₂.
    QVERIFY(std::abs(std::abs(s.firstVector().dot(svd.matrixV().col(0))) - 1.0) < 1e-9);
    QVERIFY(std::abs(s.firstVector().norm() - 1.0) < 1e-12);
}

void tst_CoreSignature::knownDecomposition()
{
    // M = U·diag(3,2,1)·Vᵀ with V a rotation about z by 30°, U's columns orthonormal.
    const double c = std::cos(M_PI / 6), s = std::sin(M_PI / 6);
    Eigen::Matrix3d v;
    v << c, -s, 0, s, c, 0, 0, 0, 1;
    Eigen::MatrixXd u(4, 3);
    u << 0.5, 0.5, 0.5, 0.5, -0.5, 0.5, 0.5, 0.5, -0.5, 0.5, -0.5, -0.5;
    const Eigen::MatrixXd m = u * Eigen::Vector3d(3, 2, 1).asDiagonal() * v.transpose();
    const MotionSignature sig = computeSignature(m);
    QVERIFY((sig.eigenvalues - Eigen::Vector3d(9, 4, 1)).norm() < 1e-12);
    for (int i = 0; i < 3; ++i)
        QVERIFY(std::abs(std::abs(sig.vectors.col(i).dot(v.col(i))) - 1.0) < 1e-12);
    QVERIFY(std::abs(sig.firstSingularValueShare() - 0.5) < 1e-12);
}

void tst_CoreSignature::rejectsDegenerateMatrices()
{
    QVERIFY_THROWS_EXCEPTION(std::invalid_argument, computeSignature(Eigen::MatrixXd::Zero(10, 4)));
    QVERIFY_THROWS_EXCEPTION(std::invalid_argument, computeSignature(Eigen::MatrixXd(0, 4)));
    Eigen::MatrixXd withNan = Eigen::MatrixXd::Ones(3, 3);
    withNan(1, 1) = std::numeric_limits<double>::quiet_NaN();
    QVERIFY_THROWS_EXCEPTION(std::invalid_argument, computeSignature(withNan));
}

void tst_CoreSignature::signatureFromGramMatchesFrames()
{
    // The signature is computed from MᵀM: handing over MᵀM directly gives the same.
    std::srand(77);
    const Eigen::MatrixXd m = Eigen::MatrixXd::Random(70, 9);
    const MotionSignature fromFrames = computeSignature(m);
    const MotionSignature fromGram = signatureFromGram(m.transpose() * m);
    QVERIFY((fromFrames.eigenvalues - fromGram.eigenvalues).norm() < 1e-12 * fromFrames.eigenvalues(0));
    for (int i = 0; i < 9; ++i)
        QVERIFY(std::abs(std::abs(fromFrames.vectors.col(i).dot(fromGram.vectors.col(i))) - 1.0) < 1e-9);
    // Descending and non-negative, as Psi expects.
    for (int i = 1; i < 9; ++i)
        QVERIFY(fromGram.eigenvalues(i) <= fromGram.eigenvalues(i - 1));
    QVERIFY(fromGram.eigenvalues.minCoeff() >= 0.0);
    QVERIFY_THROWS_EXCEPTION(std::invalid_argument, signatureFromGram(Eigen::MatrixXd::Zero(4, 4)));
    Eigen::MatrixXd infinite = Eigen::MatrixXd::Identity(3, 3);
    infinite(0, 1) = std::numeric_limits<double>::infinity();
    QVERIFY_THROWS_EXCEPTION(std::invalid_argument, signatureFromGram(infinite));
}

void tst_CoreSignature::thinTakesAreDecomposedOnTheFramesSide_data()
{
    QTest::addColumn<int>("frames");
    QTest::addColumn<int>("attributes");
    QTest::newRow("5x22") << 5 << 22;
    QTest::newRow("1x22") << 1 << 22;
    QTest::newRow("21x22") << 21 << 22;
    QTest::newRow("3x600") << 3 << 600;
}

void tst_CoreSignature::thinTakesAreDecomposedOnTheFramesSide()
{
    // Fewer frames than attributes: the moments keep the m×n centred frames, not
    // an n×n Gram matrix, and the signature holds only the vectors of non-zero
    // eigenvalues. It must agree with the n×n decomposition wherever that is
    // unique, under every normalisation.
    QFETCH(int, frames);
    QFETCH(int, attributes);
    std::srand(unsigned(frames * 7 + attributes));
    const Eigen::MatrixXd m = Eigen::MatrixXd::Random(frames, attributes).array() + 2.0;
    const TakeMoments moments = TakeMoments::of(m);
    QVERIFY(moments.isThin());
    QCOMPARE(moments.centredFrames.rows(), Eigen::Index(frames));
    QCOMPARE(moments.centredGram.size(), Eigen::Index(0));
    InputNormalisation::Accumulator accumulator;
    accumulator.add(moments);
    accumulator.add(TakeMoments::of(Eigen::MatrixXd::Random(40, attributes)));
    for (Normalisation kind : {Normalisation::None, Normalisation::Channels, Normalisation::Centred}) {
        const QString where = QString::fromLatin1(normalisationName(kind));
        const InputNormalisation normalisation = accumulator.finish(kind);
        if (kind == Normalisation::Centred && frames == 1) {
            // One frame does not move: no signature, as on the n×n side.
            QVERIFY_THROWS_EXCEPTION(std::invalid_argument, normalisation.signature(moments));
            continue;
        }
        const MotionSignature thin = normalisation.signature(moments);
        const MotionSignature square = signatureFromGram(normalisation.gram(moments));
        QVERIFY2(thin.vectors.cols() <= frames + 1, qPrintable(where));
        QCOMPARE(thin.eigenvalues.size(), Eigen::Index(attributes));
        QVERIFY2((thin.eigenvalues - square.eigenvalues).cwiseAbs().maxCoeff() <= 1e-9 * square.eigenvalues(0),
                 qPrintable(where));
        for (Eigen::Index i = 0; i < thin.vectors.cols(); ++i) {
            const bool distinct = (i == 0 || square.eigenvalues(i - 1) > 1.001 * square.eigenvalues(i))
                                  && square.eigenvalues(i) > 1.001 * square.eigenvalues(i + 1);
            if (distinct)
                QVERIFY2(std::abs(std::abs(thin.vectors.col(i).dot(square.vectors.col(i))) - 1.0) < 1e-6,
                         qPrintable(where + QStringLiteral(" vector %1").arg(i)));
        }
        // Completed to any count, the vectors stay orthonormal.
        const Eigen::Index count = std::min<Eigen::Index>(attributes, frames + 6);
        const Eigen::MatrixXd leading = thin.leadingVectors(count);
        QVERIFY2((leading.transpose() * leading - Eigen::MatrixXd::Identity(count, count)).cwiseAbs().maxCoeff() < 1e-9,
                 qPrintable(where));
        QVERIFY(leading.leftCols(thin.vectors.cols()).isApprox(thin.vectors));
        // Psi over every non-zero eigenvalue of a take with itself is 1; on the
        // first vector the two decompositions give the same Psi.
        QVERIFY2(std::abs(psiSimilarity(thin, thin, int(count)) - 1.0) < 1e-9, qPrintable(where));
        QVERIFY2(std::abs(psiSimilarity(thin, square, 1) - psiSimilarity(square, square, 1)) < 1e-6, qPrintable(where));
    }
}

void tst_CoreSignature::constantChannelIsFinite()
{
    // Idle sensors: constant columns, one of them zero. Nothing may become NaN.
    Eigen::MatrixXd m = Eigen::MatrixXd::Random(50, 6);
    m.col(2).setConstant(1.0);
    m.col(4).setZero();
    const MotionSignature sig = computeSignature(m);
    QVERIFY(sig.eigenvalues.allFinite());
    QVERIFY(sig.vectors.allFinite());
    QVERIFY((sig.eigenvalues.array() >= 0).all());
    const PsiProfile p = PsiProfile::fromSignature(sig, 6);
    QVERIFY(std::isfinite(psiSimilarity(p, p)));
}

void tst_CoreSignature::featureSignRule()
{
    std::vector<Eigen::VectorXd> rows;
    for (int i = 0; i < 20; ++i)
        rows.push_back(Eigen::VectorXd::Random(8).normalized());
    const FeatureSpace space = FeatureSpace::fromFirstVectors(rows, 5);
    QCOMPARE(space.components(), 5);
    for (const auto &u : rows) {
        const Eigen::VectorXd f = space.project(u);
        QVERIFY(f(0) >= 0);
        // u₁ and -u₁ are the same direction: same feature.
        QVERIFY((space.project(-u) - f).norm() < 1e-15);
        // Truncating u₁Z: the feature is the head of the full projection, up to the sign rule.
        const Eigen::VectorXd full = space.basis().transpose() * u;
        QVERIFY((f - (full(0) < 0 ? -full : full).head(5)).norm() < 1e-12);
    }
}

void tst_CoreSignature::featureSpaceIsFixedUntilRebuild()
{
    std::vector<Eigen::VectorXd> rows;
    for (int i = 0; i < 10; ++i)
        rows.push_back(Eigen::VectorXd::Random(6).normalized());
    const FeatureSpace space = FeatureSpace::fromFirstVectors(rows, 3);
    const FeatureSpace again = FeatureSpace::fromFirstVectors(rows, 3);
    QVERIFY((space.basis() - again.basis()).norm() < 1e-12); // deterministic column signs
    QVERIFY(std::abs((space.basis().transpose() * space.basis()).trace() - 6.0) < 1e-9);
}

void tst_CoreSignature::psiOfIdenticalTakesIsOne()
{
    const Eigen::MatrixXd m = Eigen::MatrixXd::Random(40, 22);
    const MotionSignature s = computeSignature(m);
    // With k = n every weight counts: exactly 1.
    QVERIFY(std::abs(psiSimilarity(s, s, 22) - 1.0) < 1e-12);
    // With k = 6 it is the share of the first six singular values of MᵀM.
    const double share = s.eigenvalues.head(6).sum() / s.eigenvalues.sum();
    QVERIFY(std::abs(psiSimilarity(s, s, 6) - share) < 1e-12);
}

void tst_CoreSignature::psiHandComputedPair()
{
    // Q = diag(2,1): QᵀQ = diag(4,1), u₁ = e₁, u₂ = e₂, weights 0.8, 0.2.
    // P = diag(1,1)·R(45°) rows scaled (3,1): PᵀP eigenvalues 9,1 -> 0.9, 0.1,
    // v₁ = (cos45, sin45), v₂ = (-sin45, cos45).
    Eigen::MatrixXd q(2, 2);
    q << 2, 0, 0, 1;
    const double h = std::sqrt(0.5);
    Eigen::MatrixXd p(2, 2);
    p << 3 * h, 3 * h, -h, h;
    const MotionSignature sq = computeSignature(q);
    const MotionSignature sp = computeSignature(p);
    // Ψ = ½[(0.8+0.9)·|e₁·v₁| + (0.2+0.1)·|e₂·v₂|] = ½[1.7·h + 0.3·h] = h
    QVERIFY(std::abs(psiSimilarity(sq, sp, 2) - h) < 1e-12);
    // k = 1: ½·1.7·h
    QVERIFY(std::abs(psiSimilarity(sq, sp, 1) - 0.85 * h) < 1e-12);
}

void tst_CoreSignature::psiIgnoresVectorSigns()
{
    const MotionSignature a = computeSignature(Eigen::MatrixXd::Random(30, 5));
    MotionSignature flipped = a;
    flipped.vectors.col(0) *= -1;
    flipped.vectors.col(3) *= -1;
    QVERIFY(std::abs(psiSimilarity(a, flipped, 5) - 1.0) < 1e-12);
}

void tst_CoreSignature::defaultNormalisationFollowsTheKindOfData()
{
    QVERIFY(isBodyCaptureSource("a/walk_001.bvh"));
    QVERIFY(isBodyCaptureSource("a/HDM_bd_01.AMC"));
    QVERIFY(isBodyCaptureSource("a/Eb015pi.c3d [frames 1–128]"));
    QVERIFY(!isBodyCaptureSource("tctodd1/hello-1.tsd"));
    QVERIFY(!isBodyCaptureSource("HuGaDB_v1_walking_01_00.txt [frames 1–128]"));
    QVERIFY(!isBodyCaptureSource("my.bvh.d/take"));
    QVERIFY(!isBodyCaptureSource("P5 Glove"));
    QVERIFY(defaultNormalisationFor({"x.bvh", "y.bvh", "z.tsd"}) == Normalisation::None);
    QVERIFY(defaultNormalisationFor({"x.bvh", "z.tsd"}) == Normalisation::Centred);
    QVERIFY(defaultNormalisationFor({}) == Normalisation::Centred);
}

QTEST_APPLESS_MAIN(tst_CoreSignature)
#include "tst_core_signature.moc"
